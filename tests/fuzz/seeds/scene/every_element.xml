<?xml version="1.0" encoding="UTF-8"?>
<!-- A fuzz seed: every element of a scene and most attributes, each once. -->
<scene name="every" version="1" duration="1" rate="120" substeps="4" iterations="2" min_iterations="1"
       slow_speed="0.4" self_collision="true" solver="xpbd">
  <gravity value="0 -9.81 0"/>
  <ground height="0" friction="0.7" enabled="true"/>
  <plane normal="1 0 0" offset="-3" friction="0.5"/>
  <box center="0 0.5 -2" half="1 0.5 1" rotate="0 1 0 30" friction="0.9"/>
  <sphere center="2 0.3 0" radius="0.3" friction="0.4"/>
  <character id="h" model="../human.xml" translate="0 0.02 0" rotate="0 1 0 10" scale="1" velocity="0 0 0.5"
             mode="physics" tone="0.8" clip="../clips/wave.xml" clip_start="0.1">
    <contract muscle="biceps_l" value="0.7"/>
    <bone id="forearm_l" radius="0.04" weight="0.5"/>
  </character>
  <character id="a" model="../arm.xml" translate="1 1 0" mode="kinematic"/>
  <projectile id="ball" shape="sphere" radius="0.1" mass="0.4" position="0 1.2 2" rotate="1 0 0 0"
              velocity="0 0 -12" angular_velocity="0 5 0" friction="0.5" restitution="0.3"/>
  <projectile id="crate" shape="box" half="0.2 0.2 0.2" mass="5" position="-1 2 0"/>
  <hit time="0" character="h" bone="chest" impulse="0 0 20"/>
  <hit time="0.01" character="h" bone="head" point="0 1.7 0" impulse="5 0 0"/>
  <tone time="0" character="h" value="0.2" fade="0.1"/>
  <mode time="0.005" character="a" value="physics"/>
  <contract time="0" character="a" muscle="triceps" value="1"/>
</scene>
