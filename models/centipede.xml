<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled model: a giant centipede (Scolopendra-like), 22 cm long, 70 bones. Written by
  scripts/make_centipede.py; edit the script and run it again rather than this file.

  Conventions (docs/format.md): Y up, right-handed, metres, degrees. The head is at +z; legs
  ending in _l are on the left (+x), _r on the right (-x); the number is the trunk segment.

  Trunk: 10 segments in a straight chain, 1.2 cm above the ground. A hinge cannot pass
  through straight, so each trunk joint bends one way; the axes alternate up and down the body so
  that the lateral muscles together make the S-shaped wave of a running centipede.
  Legs: one pair a segment, each coxa -> femur -> tibia, swept further back toward the tail. Three
  hinges a leg: swing (trunk -> coxa, in the horizontal plane: promotor forward, remotor back),
  lift (coxa -> femur: levator, depressor) and knee (femur -> tibia: flexor, extensor).
-->
<skeleton name="centipede" version="1">
  <bone id="trunk_0" start="0 0.012 0.11" end="0 0.012 0.088"/>
  <bone id="coxa_l0" parent="trunk_0" end="0.00584 0.01111 0.08903"/>
  <bone id="femur_l0" parent="coxa_l0" end="0.01455 0.02445 0.09057"/>
  <bone id="tibia_l0" parent="femur_l0" end="0.02108 0.00664 0.09172"/>
  <bone id="coxa_r0" parent="trunk_0" end="-0.00584 0.01111 0.08903"/>
  <bone id="femur_r0" parent="coxa_r0" end="-0.01455 0.02445 0.09057"/>
  <bone id="tibia_r0" parent="femur_r0" end="-0.02108 0.00664 0.09172"/>
  <bone id="trunk_1" parent="trunk_0" end="0 0.012 0.066"/>
  <bone id="coxa_l1" parent="trunk_1" end="0.00589 0.01111 0.06669"/>
  <bone id="femur_l1" parent="coxa_l1" end="0.01467 0.02445 0.06771"/>
  <bone id="tibia_l1" parent="femur_l1" end="0.02126 0.00664 0.06848"/>
  <bone id="coxa_r1" parent="trunk_1" end="-0.00589 0.01111 0.06669"/>
  <bone id="femur_r1" parent="coxa_r1" end="-0.01467 0.02445 0.06771"/>
  <bone id="tibia_r1" parent="femur_r1" end="-0.02126 0.00664 0.06848"/>
  <bone id="trunk_2" parent="trunk_1" end="0 0.012 0.044"/>
  <bone id="coxa_l2" parent="trunk_2" end="0.00592 0.01111 0.04435"/>
  <bone id="femur_l2" parent="coxa_l2" end="0.01475 0.02445 0.04486"/>
  <bone id="tibia_l2" parent="femur_l2" end="0.02137 0.00664 0.04524"/>
  <bone id="coxa_r2" parent="trunk_2" end="-0.00592 0.01111 0.04435"/>
  <bone id="femur_r2" parent="coxa_r2" end="-0.01475 0.02445 0.04486"/>
  <bone id="tibia_r2" parent="femur_r2" end="-0.02137 0.00664 0.04524"/>
  <bone id="trunk_3" parent="trunk_2" end="0 0.012 0.022"/>
  <bone id="coxa_l3" parent="trunk_3" end="0.00593 0.01111 0.022"/>
  <bone id="femur_l3" parent="coxa_l3" end="0.01477 0.02445 0.022"/>
  <bone id="tibia_l3" parent="femur_l3" end="0.0214 0.00664 0.022"/>
  <bone id="coxa_r3" parent="trunk_3" end="-0.00593 0.01111 0.022"/>
  <bone id="femur_r3" parent="coxa_r3" end="-0.01477 0.02445 0.022"/>
  <bone id="tibia_r3" parent="femur_r3" end="-0.0214 0.00664 0.022"/>
  <bone id="trunk_4" parent="trunk_3" end="0 0.012 0"/>
  <bone id="coxa_l4" parent="trunk_4" end="0.00592 0.01111 -0.00035"/>
  <bone id="femur_l4" parent="coxa_l4" end="0.01475 0.02445 -0.00086"/>
  <bone id="tibia_l4" parent="femur_l4" end="0.02137 0.00664 -0.00124"/>
  <bone id="coxa_r4" parent="trunk_4" end="-0.00592 0.01111 -0.00035"/>
  <bone id="femur_r4" parent="coxa_r4" end="-0.01475 0.02445 -0.00086"/>
  <bone id="tibia_r4" parent="femur_r4" end="-0.02137 0.00664 -0.00124"/>
  <bone id="trunk_5" parent="trunk_4" end="0 0.012 -0.022"/>
  <bone id="coxa_l5" parent="trunk_5" end="0.00589 0.01111 -0.02269"/>
  <bone id="femur_l5" parent="coxa_l5" end="0.01467 0.02445 -0.02371"/>
  <bone id="tibia_l5" parent="femur_l5" end="0.02126 0.00664 -0.02448"/>
  <bone id="coxa_r5" parent="trunk_5" end="-0.00589 0.01111 -0.02269"/>
  <bone id="femur_r5" parent="coxa_r5" end="-0.01467 0.02445 -0.02371"/>
  <bone id="tibia_r5" parent="femur_r5" end="-0.02126 0.00664 -0.02448"/>
  <bone id="trunk_6" parent="trunk_5" end="0 0.012 -0.044"/>
  <bone id="coxa_l6" parent="trunk_6" end="0.00584 0.01111 -0.04503"/>
  <bone id="femur_l6" parent="coxa_l6" end="0.01455 0.02445 -0.04657"/>
  <bone id="tibia_l6" parent="femur_l6" end="0.02108 0.00664 -0.04772"/>
  <bone id="coxa_r6" parent="trunk_6" end="-0.00584 0.01111 -0.04503"/>
  <bone id="femur_r6" parent="coxa_r6" end="-0.01455 0.02445 -0.04657"/>
  <bone id="tibia_r6" parent="femur_r6" end="-0.02108 0.00664 -0.04772"/>
  <bone id="trunk_7" parent="trunk_6" end="0 0.012 -0.066"/>
  <bone id="coxa_l7" parent="trunk_7" end="0.00577 0.01111 -0.06737"/>
  <bone id="femur_l7" parent="coxa_l7" end="0.01437 0.02445 -0.06941"/>
  <bone id="tibia_l7" parent="femur_l7" end="0.02082 0.00664 -0.07094"/>
  <bone id="coxa_r7" parent="trunk_7" end="-0.00577 0.01111 -0.06737"/>
  <bone id="femur_r7" parent="coxa_r7" end="-0.01437 0.02445 -0.06941"/>
  <bone id="tibia_r7" parent="femur_r7" end="-0.02082 0.00664 -0.07094"/>
  <bone id="trunk_8" parent="trunk_7" end="0 0.012 -0.088"/>
  <bone id="coxa_l8" parent="trunk_8" end="0.00568 0.01111 -0.0897"/>
  <bone id="femur_l8" parent="coxa_l8" end="0.01415 0.02445 -0.09224"/>
  <bone id="tibia_l8" parent="femur_l8" end="0.0205 0.00664 -0.09414"/>
  <bone id="coxa_r8" parent="trunk_8" end="-0.00568 0.01111 -0.0897"/>
  <bone id="femur_r8" parent="coxa_r8" end="-0.01415 0.02445 -0.09224"/>
  <bone id="tibia_r8" parent="femur_r8" end="-0.0205 0.00664 -0.09414"/>
  <bone id="trunk_9" parent="trunk_8" end="0 0.012 -0.11"/>
  <bone id="coxa_l9" parent="trunk_9" end="0.00558 0.01111 -0.11203"/>
  <bone id="femur_l9" parent="coxa_l9" end="0.01388 0.02445 -0.11505"/>
  <bone id="tibia_l9" parent="femur_l9" end="0.02011 0.00664 -0.11732"/>
  <bone id="coxa_r9" parent="trunk_9" end="-0.00558 0.01111 -0.11203"/>
  <bone id="femur_r9" parent="coxa_r9" end="-0.01388 0.02445 -0.11505"/>
  <bone id="tibia_r9" parent="femur_r9" end="-0.02011 0.00664 -0.11732"/>

  <tendon id="swing_l0" start="trunk_0" end="coxa_l0" min_angle="45.1" max_angle="120.1"/>
  <tendon id="lift_l0" start="coxa_l0" end="femur_l0" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l0" start="femur_l0" end="tibia_l0" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r0" start="trunk_0" end="coxa_r0" min_angle="45.1" max_angle="120.1"/>
  <tendon id="lift_r0" start="coxa_r0" end="femur_r0" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r0" start="femur_r0" end="tibia_r0" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_1_bend" start="trunk_0" end="trunk_1" axis="0 1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l1" start="trunk_1" end="coxa_l1" min_angle="48.4" max_angle="123.4"/>
  <tendon id="lift_l1" start="coxa_l1" end="femur_l1" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l1" start="femur_l1" end="tibia_l1" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r1" start="trunk_1" end="coxa_r1" min_angle="48.4" max_angle="123.4"/>
  <tendon id="lift_r1" start="coxa_r1" end="femur_r1" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r1" start="femur_r1" end="tibia_r1" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_2_bend" start="trunk_1" end="trunk_2" axis="0 -1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l2" start="trunk_2" end="coxa_l2" min_angle="51.7" max_angle="126.7"/>
  <tendon id="lift_l2" start="coxa_l2" end="femur_l2" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l2" start="femur_l2" end="tibia_l2" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r2" start="trunk_2" end="coxa_r2" min_angle="51.7" max_angle="126.7"/>
  <tendon id="lift_r2" start="coxa_r2" end="femur_r2" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r2" start="femur_r2" end="tibia_r2" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_3_bend" start="trunk_2" end="trunk_3" axis="0 1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l3" start="trunk_3" end="coxa_l3" min_angle="55.0" max_angle="130.0"/>
  <tendon id="lift_l3" start="coxa_l3" end="femur_l3" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l3" start="femur_l3" end="tibia_l3" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r3" start="trunk_3" end="coxa_r3" min_angle="55.0" max_angle="130.0"/>
  <tendon id="lift_r3" start="coxa_r3" end="femur_r3" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r3" start="femur_r3" end="tibia_r3" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_4_bend" start="trunk_3" end="trunk_4" axis="0 -1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l4" start="trunk_4" end="coxa_l4" min_angle="58.3" max_angle="133.3"/>
  <tendon id="lift_l4" start="coxa_l4" end="femur_l4" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l4" start="femur_l4" end="tibia_l4" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r4" start="trunk_4" end="coxa_r4" min_angle="58.3" max_angle="133.3"/>
  <tendon id="lift_r4" start="coxa_r4" end="femur_r4" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r4" start="femur_r4" end="tibia_r4" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_5_bend" start="trunk_4" end="trunk_5" axis="0 1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l5" start="trunk_5" end="coxa_l5" min_angle="61.6" max_angle="136.6"/>
  <tendon id="lift_l5" start="coxa_l5" end="femur_l5" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l5" start="femur_l5" end="tibia_l5" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r5" start="trunk_5" end="coxa_r5" min_angle="61.6" max_angle="136.6"/>
  <tendon id="lift_r5" start="coxa_r5" end="femur_r5" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r5" start="femur_r5" end="tibia_r5" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_6_bend" start="trunk_5" end="trunk_6" axis="0 -1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l6" start="trunk_6" end="coxa_l6" min_angle="64.9" max_angle="139.9"/>
  <tendon id="lift_l6" start="coxa_l6" end="femur_l6" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l6" start="femur_l6" end="tibia_l6" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r6" start="trunk_6" end="coxa_r6" min_angle="64.9" max_angle="139.9"/>
  <tendon id="lift_r6" start="coxa_r6" end="femur_r6" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r6" start="femur_r6" end="tibia_r6" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_7_bend" start="trunk_6" end="trunk_7" axis="0 1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l7" start="trunk_7" end="coxa_l7" min_angle="68.2" max_angle="143.2"/>
  <tendon id="lift_l7" start="coxa_l7" end="femur_l7" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l7" start="femur_l7" end="tibia_l7" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r7" start="trunk_7" end="coxa_r7" min_angle="68.2" max_angle="143.2"/>
  <tendon id="lift_r7" start="coxa_r7" end="femur_r7" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r7" start="femur_r7" end="tibia_r7" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_8_bend" start="trunk_7" end="trunk_8" axis="0 -1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l8" start="trunk_8" end="coxa_l8" min_angle="71.5" max_angle="146.5"/>
  <tendon id="lift_l8" start="coxa_l8" end="femur_l8" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l8" start="femur_l8" end="tibia_l8" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r8" start="trunk_8" end="coxa_r8" min_angle="71.5" max_angle="146.5"/>
  <tendon id="lift_r8" start="coxa_r8" end="femur_r8" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r8" start="femur_r8" end="tibia_r8" min_angle="19.0" max_angle="84.0"/>
  <tendon id="trunk_9_bend" start="trunk_8" end="trunk_9" axis="0 1 0" min_angle="155" max_angle="180"/>
  <tendon id="swing_l9" start="trunk_9" end="coxa_l9" min_angle="74.8" max_angle="149.8"/>
  <tendon id="lift_l9" start="coxa_l9" end="femur_l9" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_l9" start="femur_l9" end="tibia_l9" min_angle="19.0" max_angle="84.0"/>
  <tendon id="swing_r9" start="trunk_9" end="coxa_r9" min_angle="74.8" max_angle="149.8"/>
  <tendon id="lift_r9" start="coxa_r9" end="femur_r9" min_angle="85.0" max_angle="145.0"/>
  <tendon id="knee_r9" start="femur_r9" end="tibia_r9" min_angle="19.0" max_angle="84.0"/>

  <muscle id="swing_l0_promotor" bone="coxa_l0" tendon="swing_l0" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l0_remotor" bone="coxa_l0" tendon="swing_l0" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l0_levator" bone="femur_l0" tendon="lift_l0" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l0_depressor" bone="femur_l0" tendon="lift_l0" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l0_flexor" bone="tibia_l0" tendon="knee_l0" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l0_extensor" bone="tibia_l0" tendon="knee_l0" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r0_promotor" bone="coxa_r0" tendon="swing_r0" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r0_remotor" bone="coxa_r0" tendon="swing_r0" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r0_levator" bone="femur_r0" tendon="lift_r0" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r0_depressor" bone="femur_r0" tendon="lift_r0" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r0_flexor" bone="tibia_r0" tendon="knee_r0" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r0_extensor" bone="tibia_r0" tendon="knee_r0" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_1_lateral" bone="trunk_0" tendon="trunk_1_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_1_return" bone="trunk_1" tendon="trunk_1_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l1_promotor" bone="coxa_l1" tendon="swing_l1" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l1_remotor" bone="coxa_l1" tendon="swing_l1" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l1_levator" bone="femur_l1" tendon="lift_l1" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l1_depressor" bone="femur_l1" tendon="lift_l1" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l1_flexor" bone="tibia_l1" tendon="knee_l1" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l1_extensor" bone="tibia_l1" tendon="knee_l1" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r1_promotor" bone="coxa_r1" tendon="swing_r1" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r1_remotor" bone="coxa_r1" tendon="swing_r1" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r1_levator" bone="femur_r1" tendon="lift_r1" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r1_depressor" bone="femur_r1" tendon="lift_r1" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r1_flexor" bone="tibia_r1" tendon="knee_r1" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r1_extensor" bone="tibia_r1" tendon="knee_r1" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_2_lateral" bone="trunk_1" tendon="trunk_2_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_2_return" bone="trunk_2" tendon="trunk_2_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l2_promotor" bone="coxa_l2" tendon="swing_l2" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l2_remotor" bone="coxa_l2" tendon="swing_l2" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l2_levator" bone="femur_l2" tendon="lift_l2" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l2_depressor" bone="femur_l2" tendon="lift_l2" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l2_flexor" bone="tibia_l2" tendon="knee_l2" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l2_extensor" bone="tibia_l2" tendon="knee_l2" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r2_promotor" bone="coxa_r2" tendon="swing_r2" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r2_remotor" bone="coxa_r2" tendon="swing_r2" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r2_levator" bone="femur_r2" tendon="lift_r2" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r2_depressor" bone="femur_r2" tendon="lift_r2" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r2_flexor" bone="tibia_r2" tendon="knee_r2" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r2_extensor" bone="tibia_r2" tendon="knee_r2" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_3_lateral" bone="trunk_2" tendon="trunk_3_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_3_return" bone="trunk_3" tendon="trunk_3_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l3_promotor" bone="coxa_l3" tendon="swing_l3" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l3_remotor" bone="coxa_l3" tendon="swing_l3" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l3_levator" bone="femur_l3" tendon="lift_l3" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l3_depressor" bone="femur_l3" tendon="lift_l3" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l3_flexor" bone="tibia_l3" tendon="knee_l3" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l3_extensor" bone="tibia_l3" tendon="knee_l3" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r3_promotor" bone="coxa_r3" tendon="swing_r3" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r3_remotor" bone="coxa_r3" tendon="swing_r3" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r3_levator" bone="femur_r3" tendon="lift_r3" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r3_depressor" bone="femur_r3" tendon="lift_r3" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r3_flexor" bone="tibia_r3" tendon="knee_r3" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r3_extensor" bone="tibia_r3" tendon="knee_r3" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_4_lateral" bone="trunk_3" tendon="trunk_4_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_4_return" bone="trunk_4" tendon="trunk_4_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l4_promotor" bone="coxa_l4" tendon="swing_l4" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l4_remotor" bone="coxa_l4" tendon="swing_l4" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l4_levator" bone="femur_l4" tendon="lift_l4" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l4_depressor" bone="femur_l4" tendon="lift_l4" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l4_flexor" bone="tibia_l4" tendon="knee_l4" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l4_extensor" bone="tibia_l4" tendon="knee_l4" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r4_promotor" bone="coxa_r4" tendon="swing_r4" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r4_remotor" bone="coxa_r4" tendon="swing_r4" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r4_levator" bone="femur_r4" tendon="lift_r4" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r4_depressor" bone="femur_r4" tendon="lift_r4" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r4_flexor" bone="tibia_r4" tendon="knee_r4" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r4_extensor" bone="tibia_r4" tendon="knee_r4" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_5_lateral" bone="trunk_4" tendon="trunk_5_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_5_return" bone="trunk_5" tendon="trunk_5_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l5_promotor" bone="coxa_l5" tendon="swing_l5" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l5_remotor" bone="coxa_l5" tendon="swing_l5" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l5_levator" bone="femur_l5" tendon="lift_l5" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l5_depressor" bone="femur_l5" tendon="lift_l5" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l5_flexor" bone="tibia_l5" tendon="knee_l5" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l5_extensor" bone="tibia_l5" tendon="knee_l5" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r5_promotor" bone="coxa_r5" tendon="swing_r5" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r5_remotor" bone="coxa_r5" tendon="swing_r5" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r5_levator" bone="femur_r5" tendon="lift_r5" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r5_depressor" bone="femur_r5" tendon="lift_r5" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r5_flexor" bone="tibia_r5" tendon="knee_r5" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r5_extensor" bone="tibia_r5" tendon="knee_r5" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_6_lateral" bone="trunk_5" tendon="trunk_6_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_6_return" bone="trunk_6" tendon="trunk_6_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l6_promotor" bone="coxa_l6" tendon="swing_l6" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l6_remotor" bone="coxa_l6" tendon="swing_l6" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l6_levator" bone="femur_l6" tendon="lift_l6" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l6_depressor" bone="femur_l6" tendon="lift_l6" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l6_flexor" bone="tibia_l6" tendon="knee_l6" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l6_extensor" bone="tibia_l6" tendon="knee_l6" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r6_promotor" bone="coxa_r6" tendon="swing_r6" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r6_remotor" bone="coxa_r6" tendon="swing_r6" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r6_levator" bone="femur_r6" tendon="lift_r6" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r6_depressor" bone="femur_r6" tendon="lift_r6" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r6_flexor" bone="tibia_r6" tendon="knee_r6" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r6_extensor" bone="tibia_r6" tendon="knee_r6" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_7_lateral" bone="trunk_6" tendon="trunk_7_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_7_return" bone="trunk_7" tendon="trunk_7_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l7_promotor" bone="coxa_l7" tendon="swing_l7" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l7_remotor" bone="coxa_l7" tendon="swing_l7" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l7_levator" bone="femur_l7" tendon="lift_l7" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l7_depressor" bone="femur_l7" tendon="lift_l7" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l7_flexor" bone="tibia_l7" tendon="knee_l7" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l7_extensor" bone="tibia_l7" tendon="knee_l7" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r7_promotor" bone="coxa_r7" tendon="swing_r7" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r7_remotor" bone="coxa_r7" tendon="swing_r7" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r7_levator" bone="femur_r7" tendon="lift_r7" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r7_depressor" bone="femur_r7" tendon="lift_r7" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r7_flexor" bone="tibia_r7" tendon="knee_r7" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r7_extensor" bone="tibia_r7" tendon="knee_r7" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_8_lateral" bone="trunk_7" tendon="trunk_8_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_8_return" bone="trunk_8" tendon="trunk_8_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l8_promotor" bone="coxa_l8" tendon="swing_l8" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l8_remotor" bone="coxa_l8" tendon="swing_l8" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l8_levator" bone="femur_l8" tendon="lift_l8" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l8_depressor" bone="femur_l8" tendon="lift_l8" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l8_flexor" bone="tibia_l8" tendon="knee_l8" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l8_extensor" bone="tibia_l8" tendon="knee_l8" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r8_promotor" bone="coxa_r8" tendon="swing_r8" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r8_remotor" bone="coxa_r8" tendon="swing_r8" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r8_levator" bone="femur_r8" tendon="lift_r8" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r8_depressor" bone="femur_r8" tendon="lift_r8" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r8_flexor" bone="tibia_r8" tendon="knee_r8" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r8_extensor" bone="tibia_r8" tendon="knee_r8" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="trunk_9_lateral" bone="trunk_8" tendon="trunk_9_bend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="trunk_9_return" bone="trunk_9" tendon="trunk_9_bend" action="extend" radius="0.004" bulge="0.3" activation_time="0.04" deactivation_time="0.06"/>
  <muscle id="swing_l9_promotor" bone="coxa_l9" tendon="swing_l9" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_l9_remotor" bone="coxa_l9" tendon="swing_l9" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l9_levator" bone="femur_l9" tendon="lift_l9" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_l9_depressor" bone="femur_l9" tendon="lift_l9" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l9_flexor" bone="tibia_l9" tendon="knee_l9" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_l9_extensor" bone="tibia_l9" tendon="knee_l9" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r9_promotor" bone="coxa_r9" tendon="swing_r9" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="swing_r9_remotor" bone="coxa_r9" tendon="swing_r9" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r9_levator" bone="femur_r9" tendon="lift_r9" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="lift_r9_depressor" bone="femur_r9" tendon="lift_r9" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r9_flexor" bone="tibia_r9" tendon="knee_r9" radius="0.0012" activation_time="0.03" deactivation_time="0.05"/>
  <muscle id="knee_r9_extensor" bone="tibia_r9" tendon="knee_r9" action="extend" radius="0.001" activation_time="0.03" deactivation_time="0.05"/>
</skeleton>
