<!-- issue 19: a character translated by 1e308 printed null muscle centres and exited 0. -->
<scene name="far" version="1">
  <character id="a" model="../human.xml" translate="1e308 0 0"/>
</scene>
