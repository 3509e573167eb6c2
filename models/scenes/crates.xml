<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled scene: a body thrown level at 4 m/s, 0.15 m up (as in the wall scene, but lower
  and not rising, so that its legs meet the bottom crate too) meets a stack of three crates
  1.6 m ahead instead of a wall. The stack stands still until the hands reach it, is
  pushed over, and the crates tumble off each other and come to rest on the ground beyond,
  none inside another. Knocked out by the crash, the body goes limp; where it ends (across a
  crate, beside one) differs with the smallest change to the throw, and a body draped over a
  crate may take several seconds to slide off and sleep, so the scene runs 6 s.
-->
<scene name="crates" version="1" duration="6">
  <character id="thrown" model="../human.xml" translate="0 0.15 0" velocity="0 0 4" tone="0.3">
    <!-- arms raised forward, to shoulder height -->
    <contract muscle="anterior_deltoid_l" value="0.55"/>
    <contract muscle="anterior_deltoid_r" value="0.55"/>
  </character>
  <projectile id="bottom" shape="box" half="0.3 0.25 0.25" mass="30" position="0 0.25 1.6"/>
  <projectile id="middle" shape="box" half="0.25 0.2 0.2" mass="12" position="0.03 0.7 1.6"/>
  <projectile id="top" shape="box" half="0.2 0.2 0.2" mass="8" position="-0.02 1.1 1.6" rotate="0 1 0 15"/>
  <!-- knocked out by the crash: limp from half a second on -->
  <tone time="0.5" character="thrown" value="0" fade="0.25"/>
</scene>
