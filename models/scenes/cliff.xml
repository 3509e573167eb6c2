<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled scene: the paper's opening example. A character stands at the edge of a 2 m
  ledge, leaning out over it, alive (tone 1). At 0.3 s it dies: its tone fades to 0 over 0.2 s,
  and instead of hanging in the air it falls off the cliff to the ground below.
  The ledge is a box whose top is at y = 2 and whose edge runs along z = 0.
-->
<scene name="cliff" version="1" duration="3">
  <box center="0 1 -2" half="3 1 2"/>
  <character id="victim" model="../human.xml" translate="0 2.03 -0.12" rotate="1 0 0 12" tone="1">
    <!-- shins' flexors lift the toes so the soles lie flat -->
    <contract muscle="tibialis_anterior_l" value="0.9"/>
    <contract muscle="tibialis_anterior_r" value="0.9"/>
  </character>
  <tone time="0.3" character="victim" value="0" fade="0.2"/>
</scene>
