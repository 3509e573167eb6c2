<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: a front kick with the right leg, played once (not looping).

  0.0-0.5 s   wind-up: the knee cocks to 85 deg (hamstrings), the thigh comes forward 25 deg, the toes
              point (ankle theta 135) and the arms lift out to the sides (45 and 30 deg of abduction).
  0.5-0.8 s   strike: the hip snaps forward to 85 deg of flexion (theta 95) while the hamstrings let go
              and the quadriceps lock the knee straight (180); the trunk curls 10 deg into the kick.
  0.8-1.0 s   follow-through, leg extended at about hip height.
  1.0-1.9 s   the leg and arms come back down; gluteus maximus sets the thigh home (a nearly straight
              hinge is sensitive to the last few percent of activation). Rest from 2.2 s.
  Commands: knee 0.492, hip 0.057 / 0.584, ankle 0.757 / 0.913.
-->
<animation name="kick" duration="2.2">
  <!-- kicking (right) leg: wind-up 0-0.5 s, strike 0.5-0.8 s, follow-through to 1.0 s, return by 1.9 s -->
  <track muscle="hamstrings_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.492"/>
    <key time="0.55" value="0.492"/>
    <key time="0.75" value="0"/>
  </track>
  <track muscle="iliopsoas_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.35" value="0.057"/>
    <key time="0.5" value="0.057"/>
    <key time="0.8" value="0.584"/>
    <key time="1" value="0.584"/>
    <key time="1.7" value="0"/>
  </track>
  <track muscle="quadriceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.55" value="0"/>
    <key time="0.8" value="1"/>
    <key time="1" value="1"/>
    <key time="1.6" value="0"/>
  </track>
  <track muscle="gastrocnemius_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.2" value="0"/>
    <key time="0.5" value="0.757"/>
    <key time="0.8" value="0.913"/>
    <key time="1.1" value="0.913"/>
    <key time="1.7" value="0"/>
  </track>
  <track muscle="gluteus_maximus_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1.3" value="0"/>
    <key time="1.7" value="0.03"/>
    <key time="1.9" value="0.03"/>
    <key time="2.2" value="0"/>
  </track>
  <!-- the trunk curls slightly into the strike -->
  <track muscle="rectus_abdominis" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.8" value="0.041"/>
    <key time="1.1" value="0.041"/>
    <key time="1.8" value="0"/>
  </track>
  <!-- arms out to the sides for balance -->
  <track muscle="deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.4" value="0.774"/>
    <key time="1.2" value="0.774"/>
    <key time="1.9" value="0"/>
  </track>
  <track muscle="deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.4" value="0.571"/>
    <key time="1.2" value="0.571"/>
    <key time="1.9" value="0"/>
  </track>
</animation>
