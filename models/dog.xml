<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled model: a medium dog (about a Labrador: 0.575 m at the withers, 0.60 m from the
  point of the shoulder to the buttock), standing on all four paws on y = 0.
  Y up, right-handed, metres, degrees. The dog faces +z; its LEFT side is +x (_l), right -x (_r).

  Layout. The root is a short vertical "sacrum" bone; the lumbar spine, the tail and both
  hind legs branch off its upper end, so that one tendon each can move them (a child always starts
  where its parent ends). Spine: sacrum -> lumbar -> thorax -> neck -> head. The legs hang in
  sagittal planes and zig-zag as a dog's do, so every leg joint is bent at rest and its hinge
  (the plane of its two bones, default axis +-x) swings the leg fore and aft.

  Connector bones without tendons (rigid joints) put the first leg hinge in a sagittal plane:
    thorax -> withers_x -> scapula_x   (the scapula lies on the side of the chest)
    sacrum -> pelvis_x  -> ilium_x     (ilium_x slopes down and back to the hip joint, like the
                                        real ilium, so the hip can extend behind the vertical)
  Joints of several degrees of freedom (docs/format.md, "Joints"): the neck bends (a hinge) and
  turns to either side (a swing about the vertical); the tail lifts at its base (a hinge) and
  wags and twists at tail_base -> tail (a swing about the vertical and a twist); the shoulders
  and hips swing the legs fore and aft (hinges) and out to the side (swings about the body's
  long axis, z: abduction), so the dog can step sideways or pull a leg in under it.

  Actions. "flex" always means the solver's sense (theta decreases, the joint closes on the side
  where its angle opens), "extend" the opposite. Muscles are named anatomically, so where the
  angle at rest opens on the dorsal side the names look swapped but are right:
    cervicothoracic: the neck rises from the thorax, so closing it raises the head: splenius
      (a dorsal neck extensor) is the model's "flex", sternocephalicus "extend" (lowers the neck).
    carpus: the paw slopes forward of the forearm (the standing dog's carpus is dorsally bent),
      so the carpal extensors are "flex" (paw tips up) and the carpal flexors "extend" (they
      bring the paw in line with the forearm, as in the swing phase; a hinge can't pass 180).
  Everywhere else model and anatomy agree: shoulder, elbow, hip, stifle and hock flex by closing.
-->
<skeleton name="dog" version="1">
  <!-- ============================ spine, head, tail ============================ -->
  <bone id="sacrum"     start="0 0.47 -0.26" end="0 0.54 -0.26"/>  <!-- root, vertical connector -->
  <bone id="lumbar"     parent="sacrum"     end="0 0.575 -0.05"/>    <!-- loin, rising 9.5 deg -->
  <bone id="thorax"     parent="lumbar"     end="0 0.575 0.20"/>     <!-- back, level, to the withers -->
  <bone id="neck"       parent="thorax"     end="0 0.78 0.34"/>
  <bone id="head"       parent="neck"       end="0 0.70 0.56"/>      <!-- occiput to the nose -->
  <bone id="tail_base"  parent="sacrum"     end="0 0.55 -0.36"/>
  <bone id="tail"       parent="tail_base"  end="0 0.44 -0.62"/>     <!-- hangs 23 deg below level -->

  <!-- ============================ forelegs ============================ -->
  <bone id="withers_l"   parent="thorax"      end="0.06 0.56 0.20"/>
  <bone id="scapula_l"   parent="withers_l"   end="0.06 0.42 0.27"/>   <!-- down and forward -->
  <bone id="upper_arm_l" parent="scapula_l"   end="0.06 0.26 0.20"/>   <!-- humerus, down and back -->
  <bone id="forearm_l"   parent="upper_arm_l" end="0.06 0.08 0.21"/>   <!-- radius, near vertical -->
  <bone id="front_paw_l" parent="forearm_l"   end="0.06 0 0.27"/>      <!-- pastern and toes -->

  <bone id="withers_r"   parent="thorax"      end="-0.06 0.56 0.20"/>
  <bone id="scapula_r"   parent="withers_r"   end="-0.06 0.42 0.27"/>
  <bone id="upper_arm_r" parent="scapula_r"   end="-0.06 0.26 0.20"/>
  <bone id="forearm_r"   parent="upper_arm_r" end="-0.06 0.08 0.21"/>
  <bone id="front_paw_r" parent="forearm_r"   end="-0.06 0 0.27"/>

  <!-- ============================ hind legs ============================ -->
  <bone id="pelvis_l"   parent="sacrum"   end="0.065 0.53 -0.26"/>
  <bone id="ilium_l"    parent="pelvis_l" end="0.065 0.47 -0.30"/>   <!-- down and back to the hip -->
  <bone id="thigh_l"    parent="ilium_l"  end="0.065 0.29 -0.21"/>   <!-- femur, down and forward -->
  <bone id="shin_l"     parent="thigh_l"  end="0.065 0.13 -0.31"/>   <!-- tibia, down and back -->
  <bone id="hind_paw_l" parent="shin_l"   end="0.065 0 -0.26"/>      <!-- hock to the toes -->

  <bone id="pelvis_r"   parent="sacrum"   end="-0.065 0.53 -0.26"/>
  <bone id="ilium_r"    parent="pelvis_r" end="-0.065 0.47 -0.30"/>
  <bone id="thigh_r"    parent="ilium_r"  end="-0.065 0.29 -0.21"/>
  <bone id="shin_r"     parent="thigh_r"  end="-0.065 0.13 -0.31"/>
  <bone id="hind_paw_r" parent="shin_r"   end="-0.065 0 -0.26"/>

  <!-- ============================ tendons ============================
       All joints are bent at rest and use their default axes (+-x for the sagittal ones).
       Rest angles: lumbosacral ~99, thoracolumbar ~171, cervicothoracic ~124, atlanto_occipital
       ~104, tail_lift ~96, tail_wag 90, shoulder ~130, elbow ~153, carpus ~146, hip ~120,
       stifle ~121, hock ~127. Limits follow canine goniometry where it applies (shoulder
       flexion to ~60, elbow to ~40, stifle and hock to ~45, extension to ~165) and are modest
       for the spine (15-20 deg each way). origin="0" on tendons leaving a short connector. -->
  <tendon id="lumbosacral"       start="sacrum"     end="lumbar"    min_angle="85"  max_angle="115" origin="0"/>
  <tendon id="thoracolumbar"     start="lumbar"     end="thorax"    min_angle="150" max_angle="180"/>
  <tendon id="cervicothoracic"   start="thorax"     end="neck"      min_angle="95"  max_angle="175"/>
  <tendon id="atlanto_occipital" start="neck"       end="head"      min_angle="70"  max_angle="150"/>
  <tendon id="tail_lift"         start="sacrum"     end="tail_base" min_angle="65"  max_angle="150" origin="0"/>
  <!-- swings and twists, linear in angle: "flex" turns right-handed about the axis (toward
       max_angle). neck_turn about +y turns the head to the dog's left (+x); tail_wag about +y
       swings the tail's tip to the right (-x); tail_twist turns the tail about its own line;
       shoulder/hip_abduction about -z (left) / +z (right): "flex" pulls the leg in under the
       body (adduction), "extend" swings it out (abduction). -->
  <tendon id="neck_turn"         start="thorax"     end="neck"      kind="swing" axis="0 1 0" min_angle="-50" max_angle="50"/>
  <tendon id="tail_wag"          start="tail_base"  end="tail"      kind="swing" axis="0 1 0" min_angle="-40" max_angle="40"/>
  <tendon id="tail_twist"        start="tail_base"  end="tail"      kind="twist" min_angle="-30" max_angle="30"/>

  <tendon id="shoulder_l" start="scapula_l"   end="upper_arm_l" min_angle="60"  max_angle="165"/>
  <tendon id="shoulder_abduction_l" start="scapula_l" end="upper_arm_l" kind="swing" axis="0 0 -1" min_angle="-30" max_angle="10"/>
  <tendon id="elbow_l"    start="upper_arm_l" end="forearm_l"   min_angle="40"  max_angle="165"/>
  <tendon id="carpus_l"   start="forearm_l"   end="front_paw_l" min_angle="125" max_angle="180"/>
  <tendon id="hip_l"      start="ilium_l"     end="thigh_l"     min_angle="75"  max_angle="180" origin="0"/>
  <tendon id="hip_abduction_l" start="ilium_l" end="thigh_l" kind="swing" axis="0 0 -1" min_angle="-40" max_angle="10"/>
  <tendon id="stifle_l"   start="thigh_l"     end="shin_l"      min_angle="45"  max_angle="165"/>
  <tendon id="hock_l"     start="shin_l"      end="hind_paw_l"  min_angle="45"  max_angle="165"/>

  <tendon id="shoulder_r" start="scapula_r"   end="upper_arm_r" min_angle="60"  max_angle="165"/>
  <tendon id="shoulder_abduction_r" start="scapula_r" end="upper_arm_r" kind="swing" axis="0 0 1" min_angle="-30" max_angle="10"/>
  <tendon id="elbow_r"    start="upper_arm_r" end="forearm_r"   min_angle="40"  max_angle="165"/>
  <tendon id="carpus_r"   start="forearm_r"   end="front_paw_r" min_angle="125" max_angle="180"/>
  <tendon id="hip_r"      start="ilium_r"     end="thigh_r"     min_angle="75"  max_angle="180" origin="0"/>
  <tendon id="hip_abduction_r" start="ilium_r" end="thigh_r" kind="swing" axis="0 0 1" min_angle="-40" max_angle="10"/>
  <tendon id="stifle_r"   start="thigh_r"     end="shin_r"      min_angle="45"  max_angle="165"/>
  <tendon id="hock_r"     start="shin_r"      end="hind_paw_r"  min_angle="45"  max_angle="165"/>

  <!-- ============================ trunk, neck, tail muscles ============================
       lumbosacral / thoracolumbar: "flex" arches the back (front of the body tips down). -->
  <muscle id="rectus_abdominis"         bone="lumbar" tendon="lumbosacral"       action="flex"   radius="0.1"   bulge="0.15" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="longissimus"              bone="lumbar" tendon="lumbosacral"       action="extend" radius="0.09"  bulge="0.15" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="obliques"                 bone="thorax" tendon="thoracolumbar"     action="flex"   radius="0.13"  bulge="0.1"  activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="iliocostalis"             bone="thorax" tendon="thoracolumbar"     action="extend" radius="0.12"  bulge="0.1"  activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="splenius"                 bone="neck"   tendon="cervicothoracic"   action="flex"   radius="0.05"  bulge="0.3"  activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="sternocephalicus"         bone="neck"   tendon="cervicothoracic"   action="extend" radius="0.045" bulge="0.3"  activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="rectus_capitis_ventralis" bone="neck"   tendon="atlanto_occipital" action="flex"   radius="0.03"  bulge="0.3"  activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="rectus_capitis_dorsalis"  bone="neck"   tendon="atlanto_occipital" action="extend" radius="0.035" bulge="0.3"  activation_time="0.05" deactivation_time="0.1"/>
  <!-- tail: the sacrocaudal muscles lower (ventral) and lift (dorsal) it; the lateral
       intertransversarii wag it to the dog's right ("flex", toward -x) and left ("extend") -->
  <muscle id="tail_depressor" bone="tail_base" tendon="tail_lift" action="flex"   radius="0.03" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="tail_levator"   bone="tail_base" tendon="tail_lift" action="extend" radius="0.03" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="brachiocephalicus_l" bone="neck" tendon="neck_turn" action="flex"   radius="0.03" bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="brachiocephalicus_r" bone="neck" tendon="neck_turn" action="extend" radius="0.03" bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="tail_wag_r"     bone="tail"      tendon="tail_wag"  action="flex"   radius="0.02" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="tail_wag_l"     bone="tail"      tendon="tail_wag"  action="extend" radius="0.02" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="tail_twist_l"   bone="tail"      tendon="tail_twist" action="flex"   radius="0.015" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="tail_twist_r"   bone="tail"      tendon="tail_twist" action="extend" radius="0.015" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>

  <!-- ============================ leg muscles ============================
       shoulder: "flex" swings the humerus back (stance), "extend" reaches forward.
       hip: "flex" brings the thigh forward (swing), "extend" drives it back (stance). -->
  <muscle id="deltoideus_l"        bone="scapula_l"   tendon="shoulder_l" action="flex"   radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="supraspinatus_l"     bone="scapula_l"   tendon="shoulder_l" action="extend" radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="pectorals_l"         bone="scapula_l"   tendon="shoulder_abduction_l" action="flex"   radius="0.03"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="infraspinatus_l"     bone="upper_arm_l" tendon="shoulder_abduction_l" action="extend" radius="0.03"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="biceps_l"            bone="upper_arm_l" tendon="elbow_l"    action="flex"   radius="0.03"  bulge="0.4" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="triceps_l"           bone="upper_arm_l" tendon="elbow_l"    action="extend" radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="carpal_extensors_l"  bone="forearm_l"   tendon="carpus_l"   action="flex"   radius="0.025" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="carpal_flexors_l"    bone="forearm_l"   tendon="carpus_l"   action="extend" radius="0.025" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="iliopsoas_l"         bone="thigh_l"     tendon="hip_l"      action="flex"   radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="gluteals_l"          bone="thigh_l"     tendon="hip_l"      action="extend" radius="0.045" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="adductors_l"         bone="thigh_l"     tendon="hip_abduction_l" action="flex"   radius="0.035" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="gluteus_medius_l"    bone="ilium_l"     tendon="hip_abduction_l" action="extend" radius="0.035" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="hamstrings_l"        bone="thigh_l"     tendon="stifle_l"   action="flex"   radius="0.045" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="quadriceps_l"        bone="thigh_l"     tendon="stifle_l"   action="extend" radius="0.05"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="cranial_tibial_l"    bone="shin_l"      tendon="hock_l"     action="flex"   radius="0.025" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="gastrocnemius_l"     bone="shin_l"      tendon="hock_l"     action="extend" radius="0.035" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>

  <muscle id="deltoideus_r"        bone="scapula_r"   tendon="shoulder_r" action="flex"   radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="supraspinatus_r"     bone="scapula_r"   tendon="shoulder_r" action="extend" radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="pectorals_r"         bone="scapula_r"   tendon="shoulder_abduction_r" action="flex"   radius="0.03"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="infraspinatus_r"     bone="upper_arm_r" tendon="shoulder_abduction_r" action="extend" radius="0.03"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="biceps_r"            bone="upper_arm_r" tendon="elbow_r"    action="flex"   radius="0.03"  bulge="0.4" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="triceps_r"           bone="upper_arm_r" tendon="elbow_r"    action="extend" radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="carpal_extensors_r"  bone="forearm_r"   tendon="carpus_r"   action="flex"   radius="0.025" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="carpal_flexors_r"    bone="forearm_r"   tendon="carpus_r"   action="extend" radius="0.025" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="iliopsoas_r"         bone="thigh_r"     tendon="hip_r"      action="flex"   radius="0.04"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="gluteals_r"          bone="thigh_r"     tendon="hip_r"      action="extend" radius="0.045" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="adductors_r"         bone="thigh_r"     tendon="hip_abduction_r" action="flex"   radius="0.035" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="gluteus_medius_r"    bone="ilium_r"     tendon="hip_abduction_r" action="extend" radius="0.035" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="hamstrings_r"        bone="thigh_r"     tendon="stifle_r"   action="flex"   radius="0.045" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="quadriceps_r"        bone="thigh_r"     tendon="stifle_r"   action="extend" radius="0.05"  bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="cranial_tibial_r"    bone="shin_r"      tendon="hock_r"     action="flex"   radius="0.025" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
  <muscle id="gastrocnemius_r"     bone="shin_r"      tendon="hock_r"     action="extend" radius="0.035" bulge="0.3" activation_time="0.04" deactivation_time="0.08"/>
</skeleton>
