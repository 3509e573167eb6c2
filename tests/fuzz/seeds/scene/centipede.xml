<scene name="c" version="1" duration="0.2" substeps="2" iterations="1">
  <ground enabled="false"/>
  <box center="0 -0.5 0" half="5 0.5 5"/>
  <character id="c" model="../centipede.xml" translate="0 0.3 0" mode="kinematic"/>
  <mode time="0" character="c" value="physics"/>
  <hit time="0" character="c" bone="trunk_0" impulse="0 3 0"/>
</scene>
