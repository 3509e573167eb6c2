<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled scene: a light ball (0.4 kg at 12 m/s, a hard-thrown ball) strikes a standing,
  living character's left forearm from its left. The forearm is pushed along the ball's path,
  pulling its parents (upper arm, shoulder) and children (hand) with it; the character stays on
  its feet.
-->
<scene name="projectile_light" version="1" duration="2">
  <character id="target" model="../human.xml" translate="0 0.03 0" tone="1">
    <contract muscle="tibialis_anterior_l" value="0.9"/>
    <contract muscle="tibialis_anterior_r" value="0.9"/>
  </character>
  <projectile id="ball" shape="sphere" radius="0.06" mass="0.4" position="1.2 0.97 0.02" velocity="-12 0 0"/>
</scene>
