<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: a front kick with the right leg, played once (not looping).

  0.0-0.5 s   wind-up: the knee cocks to 85 deg (hamstrings 0.493), the thigh comes forward
              25 deg (iliopsoas 0.208), the toes point (ankle 135, gastrocnemius
              0.757) and the arms lift out to the sides (45 and 30 deg of abduction).
  0.5-0.8 s   strike: the hip snaps forward to 85 deg of flexion (0.708) while the hamstrings
              let go and the quadriceps lock the knee straight; the trunk curls 10 deg into the
              kick and turns 10 deg toward it.
  0.8-1.0 s   follow-through, leg extended at about hip height.
  1.0-1.9 s   the leg and arms come back down. Rest from 1.9 s to 2.2 s.
-->
<animation name="kick" duration="2.2">
  <!-- kicking (right) leg: wind-up 0-0.5 s, strike 0.5-0.8 s, follow-through to 1.0 s, return by 1.9 s -->
  <track muscle="hamstrings_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0.493"/>
    <key time="0.55" value="0.493"/>
    <key time="0.75" value="0"/>
  </track>
  <track muscle="iliopsoas_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.35" value="0.208"/>
    <key time="0.5" value="0.208"/>
    <key time="0.8" value="0.708"/>
    <key time="1" value="0.708"/>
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
  <!-- the trunk curls slightly into the strike and turns toward the kicking side -->
  <track muscle="rectus_abdominis" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.8" value="0.2"/>
    <key time="1.1" value="0.2"/>
    <key time="1.8" value="0"/>
  </track>
  <track muscle="external_oblique_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.8" value="0.286"/>
    <key time="1.1" value="0.286"/>
    <key time="1.8" value="0"/>
  </track>
  <!-- arms out to the sides for balance -->
  <track muscle="deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.4" value="0.265"/>
    <key time="1.2" value="0.265"/>
    <key time="1.9" value="0"/>
  </track>
  <track muscle="deltoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.4" value="0.176"/>
    <key time="1.2" value="0.176"/>
    <key time="1.9" value="0"/>
  </track>
</animation>
