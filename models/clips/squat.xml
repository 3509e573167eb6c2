<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: a bodyweight squat, looping every 3.2 s.

  0.3-1.3 s  down: hips flex 100 deg (theta 80), knees flex to theta 60 (115 deg from rest), ankles
             dorsiflex 15 deg (theta 87) so that the feet keep their rest pitch (flat), the trunk
             leans forward 35 deg (lumbar 160, thoracic 165) and the arms reach forward
             (shoulder flexion 125 deg: 35 deg more than horizontal makes up for the lean, so
             the arms end up level).
  1.3-1.7 s  hold at the bottom.   1.7-2.7 s  stand back up.   2.7-3.2 s  stand.

  sinew's model is kinematic and roots never move: the pelvis stays where it is and the legs
  fold up beneath it (the feet rise off y = 0), so the shape is a squat but the body does not sink.
  Commands: hip 0.765, knee 0.760, ankle 0.736, lumbar 0.165, thoracic 0.251, shoulder 0.741.
-->
<animation name="squat" duration="3.2" loop="true">
  <!-- legs: hips and knees fold, ankles dorsiflex (same commands on both sides) -->
  <track muscle="iliopsoas_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.765"/>
    <key time="1.7" value="0.765"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="hamstrings_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.76"/>
    <key time="1.7" value="0.76"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="tibialis_anterior_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.736"/>
    <key time="1.7" value="0.736"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="iliopsoas_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.765"/>
    <key time="1.7" value="0.765"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="hamstrings_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.76"/>
    <key time="1.7" value="0.76"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="tibialis_anterior_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.736"/>
    <key time="1.7" value="0.736"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <!-- trunk leans forward over the thighs -->
  <track muscle="rectus_abdominis" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.35" value="0"/>
    <key time="1.35" value="0.165"/>
    <key time="1.65" value="0.165"/>
    <key time="2.65" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="obliques" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.35" value="0"/>
    <key time="1.35" value="0.251"/>
    <key time="1.65" value="0.251"/>
    <key time="2.65" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <!-- arms reach forward, level, for balance; elbows straight -->
  <track muscle="anterior_deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.741"/>
    <key time="1.7" value="0.741"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="triceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="1"/>
    <key time="1.7" value="1"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="anterior_deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.741"/>
    <key time="1.7" value="0.741"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="triceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="1"/>
    <key time="1.7" value="1"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
</animation>
