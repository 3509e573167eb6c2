<!-- issue 19: a character nested in a box, a second gravity and a second root were dropped
     without a word. -->
<scene name="nested" version="1">
  <gravity value="0 -9.81 0"/>
  <gravity value="0 -1 0"/>
  <box center="0 1 0" half="1 1 1"><character id="a" model="../arm.xml"/></box>
</scene>
<scene name="second"/>
