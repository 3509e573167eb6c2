<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: both arms curl together, like lifting dumbbells; loops every 2.8 s.

  0.0-1.0 s  curl up: biceps to 135 deg of elbow flexion (theta 45, command 0.883); the triceps
             lets go of the straight bottom position at the same time.
  1.0-1.3 s  squeeze at the top, the wrists curling in a little (wrist 150 deg).
  1.3-2.3 s  lower slowly (the eccentric half of the lift).
  2.1-2.8 s  the triceps straightens the elbows fully (180 deg) at the bottom; the loop closes there.
  The upper arms stay still at the sides, as in a strict curl.
-->
<animation name="bicep_curl" duration="2.8" loop="true">
  <!-- left arm -->
  <track muscle="biceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.2" value="0"/>
    <key time="1.1" value="0.883"/>
    <key time="1.4" value="0.883"/>
    <key time="2.3" value="0"/>
    <key time="2.8" value="0"/>
  </track>
  <track muscle="triceps_l" interpolation="smooth">
    <key time="0" value="1"/>
    <key time="0.2" value="0"/>
    <key time="2.35" value="0"/>
    <key time="2.7" value="1"/>
    <key time="2.8" value="1"/>
  </track>
  <track muscle="wrist_flexors_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0"/>
    <key time="1.2" value="0.132"/>
    <key time="1.5" value="0.132"/>
    <key time="2" value="0"/>
  </track>
  <!-- right arm -->
  <track muscle="biceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.2" value="0"/>
    <key time="1.1" value="0.883"/>
    <key time="1.4" value="0.883"/>
    <key time="2.3" value="0"/>
    <key time="2.8" value="0"/>
  </track>
  <track muscle="triceps_r" interpolation="smooth">
    <key time="0" value="1"/>
    <key time="0.2" value="0"/>
    <key time="2.35" value="0"/>
    <key time="2.7" value="1"/>
    <key time="2.8" value="1"/>
  </track>
  <track muscle="wrist_flexors_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0"/>
    <key time="1.2" value="0.132"/>
    <key time="1.5" value="0.132"/>
    <key time="2" value="0"/>
  </track>
</animation>
