<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: an overarm throw with the right arm, played once.

  0.0-0.6 s  wind-up: the right arm goes out to the side (abduction 90, deltoid_r 0.529),
             the elbow bends to 90 (0.421) and the shoulder turns outward 85 deg (infraspinatus_r
             0.944), cocking the hand back behind the head; the trunk turns 35 deg to the right
             (external_oblique_l 0.714: 25 thoracic; multifidus_l 0.667: 10 lumbar),
             the left arm points forward (anterior_deltoid_l 0.471) and the left knee lifts.
  0.6-0.85 s throw: the trunk whips 45 deg the other way (to 10 left of front) and bends forward,
             the shoulder turns inward 60 deg (subscapularis_r 0.857) and swings the arm
             forward (flexion 70, anterior_deltoid_r 0.412, as the abduction falls to 50), the elbow straightens (triceps_r) and the wrist snaps
             (wrist_flexors_r); the left arm pulls down and back (latissimus_l).
  0.85-1.4 s follow-through: the arm comes down and across the body (pectoralis_r 0.667).
  1.4-2.4 s  back to standing.
-->
<animation name="throw" duration="2.4">
  <!-- throwing (right) arm -->
  <track muscle="deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.529"/>
    <key time="0.65" value="0.529"/>
    <key time="0.85" value="0.294"/>
    <key time="1.2" value="0.088"/>
    <key time="1.9" value="0"/>
  </track>
  <track muscle="infraspinatus_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0.944"/>
    <key time="0.65" value="0.944"/>
    <key time="0.8" value="0"/>
  </track>
  <track muscle="subscapularis_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.65" value="0"/>
    <key time="0.85" value="0.857"/>
    <key time="1.2" value="0.857"/>
    <key time="1.9" value="0"/>
  </track>
  <track muscle="anterior_deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.65" value="0"/>
    <key time="0.85" value="0.412"/>
    <key time="1.2" value="0.294"/>
    <key time="1.9" value="0"/>
  </track>
  <track muscle="pectoralis_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0"/>
    <key time="1.2" value="0.667"/>
    <key time="1.4" value="0.667"/>
    <key time="2" value="0"/>
  </track>
  <track muscle="biceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.421"/>
    <key time="0.65" value="0.421"/>
    <key time="0.8" value="0"/>
  </track>
  <track muscle="triceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.65" value="0"/>
    <key time="0.85" value="1"/>
    <key time="1.1" value="1"/>
    <key time="1.5" value="0"/>
  </track>
  <track muscle="wrist_extensors_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.571"/>
    <key time="0.7" value="0.571"/>
    <key time="0.85" value="0"/>
  </track>
  <track muscle="wrist_flexors_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.7" value="0"/>
    <key time="0.9" value="0.625"/>
    <key time="1.1" value="0.625"/>
    <key time="1.6" value="0"/>
  </track>
  <!-- trunk: turn back to the right, then whip through to the left and bend into the throw -->
  <track muscle="external_oblique_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0.714"/>
    <key time="0.65" value="0.714"/>
    <key time="0.8" value="0"/>
  </track>
  <track muscle="multifidus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0.667"/>
    <key time="0.65" value="0.667"/>
    <key time="0.8" value="0"/>
  </track>
  <track muscle="external_oblique_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.65" value="0"/>
    <key time="0.9" value="0.286"/>
    <key time="1.3" value="0.286"/>
    <key time="2" value="0"/>
  </track>
  <track muscle="rectus_abdominis" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.65" value="0"/>
    <key time="0.9" value="0.4"/>
    <key time="1.3" value="0.4"/>
    <key time="2" value="0"/>
  </track>
  <track muscle="iliocostalis_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.5"/>
    <key time="0.65" value="0.5"/>
    <key time="0.85" value="0"/>
  </track>
  <!-- the head keeps looking at the target: it turns against the trunk -->
  <track muscle="sternocleidomastoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.6" value="0.75"/>
    <key time="0.65" value="0.75"/>
    <key time="0.85" value="0"/>
  </track>
  <track muscle="sternocleidomastoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.65" value="0"/>
    <key time="0.9" value="0.25"/>
    <key time="1.3" value="0.25"/>
    <key time="2" value="0"/>
  </track>
  <!-- the left arm points at the target, then pulls down and back -->
  <track muscle="anterior_deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.471"/>
    <key time="0.65" value="0.471"/>
    <key time="0.9" value="0"/>
  </track>
  <track muscle="latissimus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.65" value="0"/>
    <key time="0.9" value="0.6"/>
    <key time="1.2" value="0.6"/>
    <key time="1.9" value="0"/>
  </track>
  <!-- legs: the left knee lifts in the wind-up and steps down into the throw -->
  <track muscle="iliopsoas_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.375"/>
    <key time="0.6" value="0.375"/>
    <key time="0.85" value="0.125"/>
    <key time="1.3" value="0.125"/>
    <key time="2" value="0"/>
  </track>
  <track muscle="hamstrings_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.203"/>
    <key time="0.6" value="0.203"/>
    <key time="0.85" value="0.012"/>
    <key time="1.3" value="0.012"/>
    <key time="2" value="0"/>
  </track>
  <track muscle="hamstrings_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.022"/>
    <key time="0.7" value="0.022"/>
    <key time="1" value="0"/>
  </track>
</animation>
