<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled scene: the paper's first external effect. A body is thrown through the air at
  a wall 1.2 m ahead (its face at z = 1.2) at 4 m/s, arms reaching forward. The hands hit first
  and stop at the wall; the elbows and shoulders give, and the body carries on until it meets
  the wall too, then drops to the ground.
-->
<scene name="wall" version="1" duration="2">
  <box center="0 1.5 1.5" half="2 1.5 0.3"/>
  <character id="thrown" model="../human.xml" translate="0 0.4 0" velocity="0 1 4" tone="0.3">
    <!-- arms raised forward, to shoulder height -->
    <contract muscle="anterior_deltoid_l" value="0.55"/>
    <contract muscle="anterior_deltoid_r" value="0.55"/>
  </character>
</scene>
