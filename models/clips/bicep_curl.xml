<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: both arms curl together, like lifting dumbbells; loops every 2.8 s.

  0.0-1.0 s  curl up: biceps to 135 deg of elbow flexion (angle 45, command 0.886), the forearms
             turning palm-up on the way (supination 40 deg, supinator 0.471); the triceps
             lets go of the straight bottom position at the same time.
  1.0-1.3 s  squeeze at the top, the wrists curling in 20 deg (wrist_flexors 0.25).
  1.3-2.3 s  lower slowly (the eccentric half of the lift).
  2.1-2.8 s  the triceps straightens the elbows fully (180 deg, 1.0) at the bottom; the loop closes there.
  The upper arms stay still at the sides, as in a strict curl.
-->
<animation name="bicep_curl" duration="2.8" loop="true">
  <!-- left arm -->
  <track muscle="biceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.886"/>
    <key time="1.3" value="0.886"/>
    <key time="2.3" value="0"/>
    <key time="2.8" value="0"/>
  </track>
  <track muscle="triceps_l" interpolation="smooth">
    <key time="0" value="1"/>
    <key time="0.3" value="0"/>
    <key time="2.1" value="0"/>
    <key time="2.5" value="1"/>
    <key time="2.8" value="1"/>
  </track>
  <track muscle="supinator_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.471"/>
    <key time="1.3" value="0.471"/>
    <key time="2.3" value="0"/>
    <key time="2.8" value="0"/>
  </track>
  <track muscle="wrist_flexors_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0.25"/>
    <key time="1.4" value="0.25"/>
    <key time="1.8" value="0"/>
    <key time="2.8" value="0"/>
  </track>
  <!-- right arm -->
  <track muscle="biceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.886"/>
    <key time="1.3" value="0.886"/>
    <key time="2.3" value="0"/>
    <key time="2.8" value="0"/>
  </track>
  <track muscle="triceps_r" interpolation="smooth">
    <key time="0" value="1"/>
    <key time="0.3" value="0"/>
    <key time="2.1" value="0"/>
    <key time="2.5" value="1"/>
    <key time="2.8" value="1"/>
  </track>
  <track muscle="supinator_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.471"/>
    <key time="1.3" value="0.471"/>
    <key time="2.3" value="0"/>
    <key time="2.8" value="0"/>
  </track>
  <track muscle="wrist_flexors_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0.25"/>
    <key time="1.4" value="0.25"/>
    <key time="1.8" value="0"/>
    <key time="2.8" value="0"/>
  </track>
</animation>
