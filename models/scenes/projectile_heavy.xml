<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled scene: a heavy ball (25 kg at 8 m/s) strikes the same standing, living
  character in the chest from the front: far more momentum than balance can take, so it knocks
  the character over backwards.
-->
<scene name="projectile_heavy" version="1" duration="2.5">
  <character id="target" model="../human.xml" translate="0 0.03 0" tone="1">
    <contract muscle="tibialis_anterior_l" value="0.9"/>
    <contract muscle="tibialis_anterior_r" value="0.9"/>
  </character>
  <projectile id="ball" shape="sphere" radius="0.15" mass="25" position="0 1.3 1.5" velocity="0 0 -8"/>
</scene>
