<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: marching in place, 100 steps a minute; loops every 1.2 s.

  Each leg in turn lifts its knee: hip flexion 75 deg (theta 105), knee flexed to theta 105 so that the
  shin hangs vertically under the knee, toes pointing slightly down (ankle theta 115). The opposite arm
  swings forward 35 deg (shoulder theta 145) with the elbow bent to 120 deg. Each lift takes 0.6 s (up 0.25,
  hold 0.1, down 0.25); the left leg leads, the right follows at 0.6 s. As the flexors let go, a light
  pulse of their antagonists (gluteus maximus, quadriceps, latissimus) sets the limb back down in time for
  the other side: a nearly straight hinge is sensitive to the last few percent of activation, which
  would otherwise take a few tenths of a second to die away.

  Arms swing forward only: the shoulder's flexion hinge is straight at rest and cannot swing the arm
  behind the body, so the other arm simply hangs while its partner swings.
  The standing leg stays where it is (roots never move), which is what marching in place looks like.
  Commands: hip 0.469, knee 0.313, ankle 0.339, shoulder 0.073, elbow 0.188.
-->
<animation name="march" duration="1.2" loop="true">
  <!-- left knee up and right arm forward from 0 s; the antagonists bring them home -->
  <track muscle="iliopsoas_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.469"/>
    <key time="0.35" value="0.469"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="hamstrings_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.313"/>
    <key time="0.35" value="0.313"/>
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
  <track muscle="gluteus_maximus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.35" value="0"/>
    <key time="0.6" value="0.1"/>
    <key time="0.85" value="0.1"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="quadriceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.35" value="0"/>
    <key time="0.6" value="0.05"/>
    <key time="0.85" value="0.05"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="anterior_deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.073"/>
    <key time="0.35" value="0.073"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="biceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.188"/>
    <key time="0.35" value="0.188"/>
    <key time="0.6" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="latissimus_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.35" value="0"/>
    <key time="0.6" value="0.02"/>
    <key time="0.85" value="0.02"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0"/>
  </track>
  <!-- right knee up and left arm forward from 0.6 s; the antagonists bring them home -->
  <track muscle="iliopsoas_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.469"/>
    <key time="0.95" value="0.469"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="hamstrings_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.313"/>
    <key time="0.95" value="0.313"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="gastrocnemius_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.339"/>
    <key time="0.95" value="0.339"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="gluteus_maximus_r" interpolation="smooth">
    <key time="0" value="0.1"/>
    <key time="0.25" value="0.1"/>
    <key time="0.4" value="0"/>
    <key time="0.95" value="0"/>
    <key time="1.2" value="0.1"/>
  </track>
  <track muscle="quadriceps_r" interpolation="smooth">
    <key time="0" value="0.05"/>
    <key time="0.25" value="0.05"/>
    <key time="0.4" value="0"/>
    <key time="0.95" value="0"/>
    <key time="1.2" value="0.05"/>
  </track>
  <track muscle="anterior_deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.073"/>
    <key time="0.95" value="0.073"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="biceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0"/>
    <key time="0.85" value="0.188"/>
    <key time="0.95" value="0.188"/>
    <key time="1.2" value="0"/>
  </track>
  <track muscle="latissimus_l" interpolation="smooth">
    <key time="0" value="0.02"/>
    <key time="0.25" value="0.02"/>
    <key time="0.4" value="0"/>
    <key time="0.95" value="0"/>
    <key time="1.2" value="0.02"/>
  </track>
</animation>
