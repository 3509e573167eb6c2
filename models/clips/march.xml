<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: marching in place, 100 steps a minute; loops every 1.2 s.

  Each leg in turn lifts its knee: hip flexion 75 deg (iliopsoas 0.625), knee flexed to 105 deg so
  that the shin hangs vertically under the knee (0.314), toes pointing slightly down (ankle 115,
  0.339). The opposite arm swings forward 35 deg (anterior_deltoid 0.206) with the elbow bent to
  120 deg (0.19), while the arm on the lifting leg's side swings back 20 deg (latissimus 0.4):
  the shoulder's flexion is a swing, which turns both ways from the hanging arm. Each lift takes
  0.6 s (up 0.25, hold 0.1, down 0.25); the left leg leads, the right follows at 0.6 s.
  The standing leg stays where it is (roots never move), which is what marching in place looks like.
-->
<animation name="march" duration="1.2" loop="true">
  <!-- left knee up, right arm forward and left arm back from 0 s -->
  <track muscle="iliopsoas_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.625"/>
    <key time="0.35" value="0.625"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="hamstrings_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.314"/>
    <key time="0.35" value="0.314"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="gastrocnemius_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.339"/>
    <key time="0.35" value="0.339"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="anterior_deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.206"/>
    <key time="0.35" value="0.206"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="biceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.19"/>
    <key time="0.35" value="0.19"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="latissimus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.4"/>
    <key time="0.35" value="0.4"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <!-- right knee up, left arm forward and right arm back from 0.6 s -->
  <track muscle="iliopsoas_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.625"/>
    <key time="0.95" value="0.625"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="hamstrings_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.314"/>
    <key time="0.95" value="0.314"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="gastrocnemius_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.339"/>
    <key time="0.95" value="0.339"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="anterior_deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.206"/>
    <key time="0.95" value="0.206"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="biceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.19"/>
    <key time="0.95" value="0.19"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="latissimus_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.4"/>
    <key time="0.95" value="0.4"/>
    <key time="1.2" value="0"/>
  </track>
</animation>
