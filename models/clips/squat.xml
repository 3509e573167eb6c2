<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: a bodyweight squat, looping every 3.2 s.

  0.3-1.3 s  down: hips flex 100 deg (iliopsoas 0.833), knees flex to 60 deg (hamstrings 0.76),
             ankles dorsiflex 15 deg (angle 87, tibialis_anterior 0.737) so that the feet keep their
             rest pitch (flat), the trunk leans forward 35 deg (lumbar 20, rectus_abdominis 0.4;
             thoracic 15, obliques 0.5) and the arms reach forward (shoulder flexion 125 deg,
             anterior_deltoid 0.735: 35 deg more than horizontal makes up for the lean, so the arms
             end up level).
  1.3-1.7 s  hold at the bottom.   1.7-2.7 s  stand back up.   2.7-3.2 s  stand.

  sinew's model is kinematic and roots never move: the pelvis stays where it is and the legs
  fold up beneath it (the feet rise off y = 0), so the shape is a squat but the body does not sink.
-->
<animation name="squat" duration="3.2" loop="true">
  <!-- legs: hips and knees fold, ankles dorsiflex (same commands on both sides) -->
  <track muscle="iliopsoas_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.833"/>
    <key time="1.7" value="0.833"/>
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
    <key time="1.3" value="0.737"/>
    <key time="1.7" value="0.737"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="iliopsoas_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.833"/>
    <key time="1.7" value="0.833"/>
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
    <key time="1.3" value="0.737"/>
    <key time="1.7" value="0.737"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <!-- trunk leans forward over the thighs -->
  <track muscle="rectus_abdominis" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.4"/>
    <key time="1.7" value="0.4"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="obliques" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.5"/>
    <key time="1.7" value="0.5"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <!-- arms reach forward, level, for balance; elbows straight -->
  <track muscle="anterior_deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.735"/>
    <key time="1.7" value="0.735"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="anterior_deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="0.735"/>
    <key time="1.7" value="0.735"/>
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
  <track muscle="triceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.3" value="0"/>
    <key time="1.3" value="1"/>
    <key time="1.7" value="1"/>
    <key time="2.7" value="0"/>
    <key time="3.2" value="0"/>
  </track>
</animation>
