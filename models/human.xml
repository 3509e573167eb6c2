<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled model: an adult human, 1.78 m tall, standing with feet on y = 0.

  Conventions (docs/format.md): Y up, right-handed, metres, degrees. The body faces +z, so its
  LEFT side is +x; bones and muscles ending in _l are on the left (+x), _r on the right (-x).
  Proportions follow standard anthropometric tables for a 1.78 m adult: hip joint 0.94 m,
  knee 0.49 m, ankle 0.08 m, shoulder joint 1.42 m, elbow 1.09 m, wrist 0.83 m, fingertips 0.66 m.

  Every bone is an anatomical part; the shortest is the pelvis (sacrum, 6 cm). Joints of up to
  three degrees of freedom (docs/format.md, "Joints") replace the connector bones of the older
  model: a joint's tendons turn its bone in the order written (bends and swings, then the twist),
  each about an axis carried by the parent and by the joint's earlier turns.

    joint               bone          degrees of freedom (tendons, in turning order)
    lumbar              spine         flexion, side bend, rotation
    thoracic            chest         flexion, side bend, rotation
    cervical            neck          flexion, side bend, rotation
    atlanto-occipital   head          nod, rotation (atlanto-axial)
    sternoclavicular    clavicle_*    elevation (bend), protraction
    shoulder            upper_arm_*   flexion, abduction, rotation; cone
    elbow + radioulnar  forearm_*     elbow (bend), pronation/supination
    wrist               hand_*        flexion, deviation
    hip                 thigh_*       flexion, abduction, rotation; cone
    knee                shin_*        knee (bend)
    ankle + subtalar    foot_*        ankle (bend), inversion

  Kinds: a bend is the paper's law of cosines (its "flex" muscle closes the joint angle toward
  min_angle, its "extend" muscle opens it toward max_angle, at most straight); a swing or twist
  is linear in angle, its "flex" muscle turning it toward max_angle (a right-handed turn about
  its axis), its "extend" muscle toward min_angle (the other way). A twist turns a bone about its
  own line, which points away from the joint: for the upper arms and thighs that is -y, so a
  positive twist turns the front of the limb toward -x: inward on the left, outward on the
  right. The twist muscles are named for what they do, so the left and right ones swap
  "flex" and "extend" (subscapularis_l flexes, subscapularis_r extends: both rotate inward).
  Likewise the side bends and turns of the trunk and neck: "flex" bends or turns to the left.

  Ranges follow standard goniometry (AAOS), trimmed where one joint here stands for several:
  lumbar flexion 50 / extension 25 / side 25 / rotation 15; thoracic 30 / 20 / 20 / 35; neck
  45 / 45 / 35 / 40 and the atlanto-axial turn 40 (the head turns 80 each way in all);
  shoulder flexion 170 / extension 50, abduction 170 / adduction 45 (across the body), rotation
  70 inward and 90 outward; elbow flexion 145; forearm pronation 80, supination 85; wrist
  flexion 80 / extension 70, radial 20 / ulnar 30; hip flexion 120 / extension 20, abduction 45 /
  adduction 30, rotation 40 / 45; knee 140; ankle dorsiflexion 20 / plantarflexion 50;
  inversion 30 / eversion 20.

  Muscles are named after the main anatomical muscle (group) that performs the motion; each sits
  on one of its tendon's two bones. activation_time / deactivation_time are first-order time
  constants (s) of real muscle.
-->
<skeleton name="human" version="1">
  <!-- ============================ trunk ============================ -->
  <bone id="pelvis" start="0 0.98 0" end="0 1.04 0"/>  <!-- root: sacrum up to the lumbosacral joint -->
  <bone id="spine"  parent="pelvis" end="0 1.28 0"/>   <!-- lumbar spine -->
  <bone id="chest"  parent="spine"  end="0 1.44 0"/>   <!-- thoracic spine, up to the sternal notch -->
  <bone id="neck"   parent="chest"  end="0 1.56 0"/>   <!-- cervical spine, up to the skull base -->
  <bone id="head"   parent="neck"   end="0 1.78 0"/>   <!-- skull, up to the crown -->

  <!-- ============================ left arm (+x) ============================ -->
  <bone id="clavicle_l"  parent="chest"       end="0.18 1.42 0"/>  <!-- sternum to the shoulder joint -->
  <bone id="upper_arm_l" parent="clavicle_l"  end="0.18 1.09 0"/>  <!-- humerus 0.33 m, straight down -->
  <!-- forearm 0.26 m tilted 10 deg forward (elbow 170 deg at rest, palms forward) -->
  <bone id="forearm_l"   parent="upper_arm_l" end="0.18 0.834 0.0451"/>
  <!-- hand 0.18 m, another 10 deg forward (a relaxed hand) -->
  <bone id="hand_l"      parent="forearm_l"   end="0.18 0.6648 0.1067"/>

  <!-- ============================ right arm (-x) ============================ -->
  <bone id="clavicle_r"  parent="chest"       end="-0.18 1.42 0"/>
  <bone id="upper_arm_r" parent="clavicle_r"  end="-0.18 1.09 0"/>
  <bone id="forearm_r"   parent="upper_arm_r" end="-0.18 0.834 0.0451"/>
  <bone id="hand_r"      parent="forearm_r"   end="-0.18 0.6648 0.1067"/>

  <!-- ============================ left leg (+x) ============================ -->
  <bone id="hip_l"   parent="pelvis"  end="0.09 0.94 0"/>      <!-- hip bone: sacrum to the hip joint -->
  <bone id="thigh_l" parent="hip_l"   end="0.09 0.49 0"/>      <!-- femur, 0.45 m down -->
  <!-- shin 0.41 m, 5 deg back from vertical (knee ~175 deg at rest: soft, not locked) -->
  <bone id="shin_l"  parent="thigh_l" end="0.09 0.08 -0.036"/>
  <bone id="foot_l"  parent="shin_l"  end="0.09 0.02 0.16"/>   <!-- ankle to toe tips -->

  <!-- ============================ right leg (-x) ============================ -->
  <bone id="hip_r"   parent="pelvis"  end="-0.09 0.94 0"/>
  <bone id="thigh_r" parent="hip_r"   end="-0.09 0.49 0"/>
  <bone id="shin_r"  parent="thigh_r" end="-0.09 0.08 -0.036"/>
  <bone id="foot_r"  parent="shin_r"  end="-0.09 0.02 0.16"/>

  <!-- ============================ trunk and neck tendons ============================
       Straight at rest; swings about +x bend the upper body forward (+z), about -z to the left
       (+x); twists about +y turn the front toward the left. -->
  <tendon id="lumbar_flexion"   start="pelvis" end="spine" kind="swing" axis="1 0 0"  min_angle="-25" max_angle="50"/>
  <tendon id="lumbar_side"      start="pelvis" end="spine" kind="swing" axis="0 0 -1" min_angle="-25" max_angle="25"/>
  <tendon id="lumbar_rotation"  start="pelvis" end="spine" kind="twist" min_angle="-15" max_angle="15"/>
  <tendon id="thoracic_flexion"  start="spine" end="chest" kind="swing" axis="1 0 0"  min_angle="-20" max_angle="30"/>
  <tendon id="thoracic_side"     start="spine" end="chest" kind="swing" axis="0 0 -1" min_angle="-20" max_angle="20"/>
  <tendon id="thoracic_rotation" start="spine" end="chest" kind="twist" min_angle="-35" max_angle="35"/>
  <tendon id="cervical_flexion"  start="chest" end="neck" kind="swing" axis="1 0 0"  min_angle="-45" max_angle="45"/>
  <tendon id="cervical_side"     start="chest" end="neck" kind="swing" axis="0 0 -1" min_angle="-35" max_angle="35"/>
  <tendon id="cervical_rotation" start="chest" end="neck" kind="twist" min_angle="-40" max_angle="40"/>
  <tendon id="head_nod"          start="neck"  end="head" kind="swing" axis="1 0 0"  min_angle="-20" max_angle="25"/>
  <tendon id="head_rotation"     start="neck"  end="head" kind="twist" min_angle="-40" max_angle="40"/>

  <!-- ============================ arm tendons ============================
       clavicle_elevation: bent ~84 deg at rest, implied axis (0 0 -1) left / (0 0 1) right:
         "flex" lowers the shoulder 10 deg, "extend" lifts it 40 deg.
       clavicle_protraction: swing about -y (left) / +y (right): "flex" draws the shoulder
         forward 25 deg, "extend" back 20 deg.
       shoulder_flexion: swing about -x: "flex" raises the arm forward and up, to 170 (overhead).
       shoulder_abduction: swing about -z (left) / +z (right): "flex" adducts (in toward and
         across the body, 45), "extend" abducts (out to the side and up, 170). It turns first,
         in the rest frame, and the flexion carries it: with the arm raised forward it swings
         the arm across the chest or out to the side.
       shoulder_rotation: twist about the humerus, -70..90 on the left, -90..70 on the right.
       elbow: 170 deg at rest, implied axis (-1 0 0): flexion to 35.
       forearm_rotation: twist about the forearm: pronation 80, supination 85.
       wrist_flexion: swing about -x: palmar flexion 80, extension 70.
       wrist_deviation: swing about +z (left) / -z (right), made square to the hand: radial 20,
         ulnar 30. -->
  <tendon id="clavicle_elevation_l"   start="chest"       end="clavicle_l"  min_angle="74" max_angle="124"/>
  <tendon id="clavicle_protraction_l" start="chest"       end="clavicle_l"  kind="swing" axis="0 -1 0" min_angle="-20" max_angle="25"/>
  <tendon id="shoulder_flexion_l"     start="clavicle_l"  end="upper_arm_l" kind="swing" axis="-1 0 0" min_angle="-50" max_angle="170" cone="170"/>
  <tendon id="shoulder_abduction_l"   start="clavicle_l"  end="upper_arm_l" kind="swing" axis="0 0 -1" min_angle="-170" max_angle="45"/>
  <tendon id="shoulder_rotation_l"    start="clavicle_l"  end="upper_arm_l" kind="twist" min_angle="-90" max_angle="70"/>
  <tendon id="elbow_l"                start="upper_arm_l" end="forearm_l"   min_angle="35" max_angle="180"/>
  <tendon id="forearm_rotation_l"     start="upper_arm_l" end="forearm_l"   kind="twist" min_angle="-85" max_angle="80"/>
  <tendon id="wrist_flexion_l"        start="forearm_l"   end="hand_l"      kind="swing" axis="-1 0 0" min_angle="-70" max_angle="80"/>
  <tendon id="wrist_deviation_l"      start="forearm_l"   end="hand_l"      kind="swing" axis="0 0 1"  min_angle="-30" max_angle="20"/>

  <tendon id="clavicle_elevation_r"   start="chest"       end="clavicle_r"  min_angle="74" max_angle="124"/>
  <tendon id="clavicle_protraction_r" start="chest"       end="clavicle_r"  kind="swing" axis="0 1 0" min_angle="-20" max_angle="25"/>
  <tendon id="shoulder_flexion_r"     start="clavicle_r"  end="upper_arm_r" kind="swing" axis="-1 0 0" min_angle="-50" max_angle="170" cone="170"/>
  <tendon id="shoulder_abduction_r"   start="clavicle_r"  end="upper_arm_r" kind="swing" axis="0 0 1"  min_angle="-170" max_angle="45"/>
  <tendon id="shoulder_rotation_r"    start="clavicle_r"  end="upper_arm_r" kind="twist" min_angle="-70" max_angle="90"/>
  <tendon id="elbow_r"                start="upper_arm_r" end="forearm_r"   min_angle="35" max_angle="180"/>
  <tendon id="forearm_rotation_r"     start="upper_arm_r" end="forearm_r"   kind="twist" min_angle="-80" max_angle="85"/>
  <tendon id="wrist_flexion_r"        start="forearm_r"   end="hand_r"      kind="swing" axis="-1 0 0" min_angle="-70" max_angle="80"/>
  <tendon id="wrist_deviation_r"      start="forearm_r"   end="hand_r"      kind="swing" axis="0 0 -1" min_angle="-30" max_angle="20"/>

  <!-- ============================ leg tendons ============================
       hip_flexion: swing about -x: "flex" raises the thigh forward 120, "extend" takes it back 20.
       hip_abduction: swing about -z (left) / +z (right): "flex" adducts 30, "extend" abducts 45.
       hip_rotation: twist about the femur: -45..40 on the left, -40..45 on the right.
       knee: ~175 deg at rest, implied axis (1 0 0): flexion folds the shin backward (-z),
         140 deg from straight (min 40); the quadriceps locks it straight (180).
       ankle: ~102 deg at rest (the foot slopes from the ankle down to the toes), implied axis
         (-1 0 0): "flex" is dorsiflexion (toes up) 20 deg (min 82), "extend" is plantarflexion
         (toes down) 50 deg (max 152).
       subtalar: swing about -y (left) / +y (right), made square to the foot: "flex" turns the
         sole and toes inward 30 (inversion), "extend" outward 20 (eversion). -->
  <tendon id="hip_flexion_l"   start="hip_l"   end="thigh_l" kind="swing" axis="-1 0 0" min_angle="-20" max_angle="120" cone="125"/>
  <tendon id="hip_abduction_l" start="hip_l"   end="thigh_l" kind="swing" axis="0 0 -1" min_angle="-45" max_angle="30"/>
  <tendon id="hip_rotation_l"  start="hip_l"   end="thigh_l" kind="twist" min_angle="-45" max_angle="40"/>
  <tendon id="knee_l"          start="thigh_l" end="shin_l"  min_angle="40" max_angle="180"/>
  <tendon id="ankle_l"         start="shin_l"  end="foot_l"  min_angle="82" max_angle="152"/>
  <tendon id="subtalar_l"      start="shin_l"  end="foot_l"  kind="swing" axis="0 -1 0" min_angle="-20" max_angle="30"/>

  <tendon id="hip_flexion_r"   start="hip_r"   end="thigh_r" kind="swing" axis="-1 0 0" min_angle="-20" max_angle="120" cone="125"/>
  <tendon id="hip_abduction_r" start="hip_r"   end="thigh_r" kind="swing" axis="0 0 1"  min_angle="-45" max_angle="30"/>
  <tendon id="hip_rotation_r"  start="hip_r"   end="thigh_r" kind="twist" min_angle="-40" max_angle="45"/>
  <tendon id="knee_r"          start="thigh_r" end="shin_r"  min_angle="40" max_angle="180"/>
  <tendon id="ankle_r"         start="shin_r"  end="foot_r"  min_angle="82" max_angle="152"/>
  <tendon id="subtalar_r"      start="shin_r"  end="foot_r"  kind="swing" axis="0 1 0"  min_angle="-20" max_angle="30"/>

  <!-- ============================ trunk muscles ============================
       Big, slow muscles that bulge little; their ellipsoids also give the trunk its volume. -->
  <muscle id="rectus_abdominis"     bone="spine" tendon="lumbar_flexion"    action="flex"   radius="0.11"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="erector_spinae"       bone="spine" tendon="lumbar_flexion"    action="extend" radius="0.09"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="quadratus_lumborum_l" bone="spine" tendon="lumbar_side"       action="flex"   radius="0.04"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="quadratus_lumborum_r" bone="spine" tendon="lumbar_side"       action="extend" radius="0.04"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="multifidus_r"         bone="spine" tendon="lumbar_rotation"   action="flex"   radius="0.03"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="multifidus_l"         bone="spine" tendon="lumbar_rotation"   action="extend" radius="0.03"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="obliques"             bone="chest" tendon="thoracic_flexion"  action="flex"   radius="0.13"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="longissimus"          bone="chest" tendon="thoracic_flexion"  action="extend" radius="0.11"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="iliocostalis_l"       bone="chest" tendon="thoracic_side"     action="flex"   radius="0.04"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="iliocostalis_r"       bone="chest" tendon="thoracic_side"     action="extend" radius="0.04"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="external_oblique_r"   bone="chest" tendon="thoracic_rotation" action="flex"   radius="0.05"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="external_oblique_l"   bone="chest" tendon="thoracic_rotation" action="extend" radius="0.05"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>

  <!-- ============================ neck muscles ============================ -->
  <muscle id="longus_colli"           bone="neck" tendon="cervical_flexion"  action="flex"   radius="0.04"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="splenius"               bone="neck" tendon="cervical_flexion"  action="extend" radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="scalenes_l"             bone="neck" tendon="cervical_side"     action="flex"   radius="0.025" bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="scalenes_r"             bone="neck" tendon="cervical_side"     action="extend" radius="0.025" bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <!-- one sternocleidomastoid turns the head to the other side -->
  <muscle id="sternocleidomastoid_r"  bone="neck" tendon="cervical_rotation" action="flex"   radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="sternocleidomastoid_l"  bone="neck" tendon="cervical_rotation" action="extend" radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <!-- the head's nodders sit on the skull: their ellipsoids are the head, the flexor's in front
       (the face) and the extensor's behind, so that its turns can be seen -->
  <muscle id="longus_capitis"         bone="head" tendon="head_nod"          action="flex"   radius="0.05"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="semispinalis_capitis"   bone="head" tendon="head_nod"          action="extend" radius="0.085" bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <!-- the inferior oblique turns the head (at the atlas) to its own side -->
  <muscle id="obliquus_capitis_l"     bone="neck" tendon="head_rotation"     action="flex"   radius="0.02"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="obliquus_capitis_r"     bone="neck" tendon="head_rotation"     action="extend" radius="0.02"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>

  <!-- ============================ left arm muscles ============================ -->
  <muscle id="subclavius_l"         bone="clavicle_l"  tendon="clavicle_elevation_l"   action="flex"   radius="0.02"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="trapezius_l"          bone="clavicle_l"  tendon="clavicle_elevation_l"   action="extend" radius="0.04"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="serratus_anterior_l"  bone="clavicle_l"  tendon="clavicle_protraction_l" action="flex"   radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="rhomboids_l"          bone="clavicle_l"  tendon="clavicle_protraction_l" action="extend" radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="anterior_deltoid_l"   bone="upper_arm_l" tendon="shoulder_flexion_l"     action="flex"   radius="0.035" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="latissimus_l"         bone="upper_arm_l" tendon="shoulder_flexion_l"     action="extend" radius="0.03"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="pectoralis_l"         bone="clavicle_l"  tendon="shoulder_abduction_l"   action="flex"   radius="0.05"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="deltoid_l"            bone="upper_arm_l" tendon="shoulder_abduction_l"   action="extend" radius="0.045" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="subscapularis_l"      bone="upper_arm_l" tendon="shoulder_rotation_l"    action="flex"   radius="0.025" bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="infraspinatus_l"      bone="upper_arm_l" tendon="shoulder_rotation_l"    action="extend" radius="0.025" bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="biceps_l"             bone="upper_arm_l" tendon="elbow_l"                action="flex"   radius="0.04"  bulge="0.6" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="triceps_l"            bone="upper_arm_l" tendon="elbow_l"                action="extend" radius="0.042" bulge="0.4" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="pronator_teres_l"     bone="forearm_l"   tendon="forearm_rotation_l"     action="flex"   radius="0.02"  bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="supinator_l"          bone="forearm_l"   tendon="forearm_rotation_l"     action="extend" radius="0.02"  bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="wrist_flexors_l"      bone="forearm_l"   tendon="wrist_flexion_l"        action="flex"   radius="0.03"  bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="wrist_extensors_l"    bone="forearm_l"   tendon="wrist_flexion_l"        action="extend" radius="0.028" bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="flexor_carpi_radialis_l" bone="forearm_l" tendon="wrist_deviation_l"     action="flex"   radius="0.015" bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="flexor_carpi_ulnaris_l"  bone="forearm_l" tendon="wrist_deviation_l"     action="extend" radius="0.015" bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>

  <!-- ============================ right arm muscles ============================ -->
  <muscle id="subclavius_r"         bone="clavicle_r"  tendon="clavicle_elevation_r"   action="flex"   radius="0.02"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="trapezius_r"          bone="clavicle_r"  tendon="clavicle_elevation_r"   action="extend" radius="0.04"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="serratus_anterior_r"  bone="clavicle_r"  tendon="clavicle_protraction_r" action="flex"   radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="rhomboids_r"          bone="clavicle_r"  tendon="clavicle_protraction_r" action="extend" radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="anterior_deltoid_r"   bone="upper_arm_r" tendon="shoulder_flexion_r"     action="flex"   radius="0.035" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="latissimus_r"         bone="upper_arm_r" tendon="shoulder_flexion_r"     action="extend" radius="0.03"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="pectoralis_r"         bone="clavicle_r"  tendon="shoulder_abduction_r"   action="flex"   radius="0.05"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="deltoid_r"            bone="upper_arm_r" tendon="shoulder_abduction_r"   action="extend" radius="0.045" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="infraspinatus_r"      bone="upper_arm_r" tendon="shoulder_rotation_r"    action="flex"   radius="0.025" bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="subscapularis_r"      bone="upper_arm_r" tendon="shoulder_rotation_r"    action="extend" radius="0.025" bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="biceps_r"             bone="upper_arm_r" tendon="elbow_r"                action="flex"   radius="0.04"  bulge="0.6" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="triceps_r"            bone="upper_arm_r" tendon="elbow_r"                action="extend" radius="0.042" bulge="0.4" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="supinator_r"          bone="forearm_r"   tendon="forearm_rotation_r"     action="flex"   radius="0.02"  bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="pronator_teres_r"     bone="forearm_r"   tendon="forearm_rotation_r"     action="extend" radius="0.02"  bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="wrist_flexors_r"      bone="forearm_r"   tendon="wrist_flexion_r"        action="flex"   radius="0.03"  bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="wrist_extensors_r"    bone="forearm_r"   tendon="wrist_flexion_r"        action="extend" radius="0.028" bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="flexor_carpi_radialis_r" bone="forearm_r" tendon="wrist_deviation_r"     action="flex"   radius="0.015" bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="flexor_carpi_ulnaris_r"  bone="forearm_r" tendon="wrist_deviation_r"     action="extend" radius="0.015" bulge="0.3" activation_time="0.05" deactivation_time="0.1"/>

  <!-- ============================ left leg muscles ============================ -->
  <muscle id="iliopsoas_l"          bone="thigh_l" tendon="hip_flexion_l"   action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_maximus_l"    bone="thigh_l" tendon="hip_flexion_l"   action="extend" radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="adductors_l"          bone="hip_l"   tendon="hip_abduction_l" action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_medius_l"     bone="hip_l"   tendon="hip_abduction_l" action="extend" radius="0.055" bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_minimus_l"    bone="hip_l"   tendon="hip_rotation_l"  action="flex"   radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="piriformis_l"         bone="hip_l"   tendon="hip_rotation_l"  action="extend" radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="hamstrings_l"         bone="thigh_l" tendon="knee_l"          action="flex"   radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="quadriceps_l"         bone="thigh_l" tendon="knee_l"          action="extend" radius="0.07"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="tibialis_anterior_l"  bone="shin_l"  tendon="ankle_l"         action="flex"   radius="0.03"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="gastrocnemius_l"      bone="shin_l"  tendon="ankle_l"         action="extend" radius="0.05"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="tibialis_posterior_l" bone="shin_l"  tendon="subtalar_l"      action="flex"   radius="0.02"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="peroneus_longus_l"    bone="shin_l"  tendon="subtalar_l"      action="extend" radius="0.02"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>

  <!-- ============================ right leg muscles ============================ -->
  <muscle id="iliopsoas_r"          bone="thigh_r" tendon="hip_flexion_r"   action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_maximus_r"    bone="thigh_r" tendon="hip_flexion_r"   action="extend" radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="adductors_r"          bone="hip_r"   tendon="hip_abduction_r" action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_medius_r"     bone="hip_r"   tendon="hip_abduction_r" action="extend" radius="0.055" bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="piriformis_r"         bone="hip_r"   tendon="hip_rotation_r"  action="flex"   radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_minimus_r"    bone="hip_r"   tendon="hip_rotation_r"  action="extend" radius="0.03"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="hamstrings_r"         bone="thigh_r" tendon="knee_r"          action="flex"   radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="quadriceps_r"         bone="thigh_r" tendon="knee_r"          action="extend" radius="0.07"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="tibialis_anterior_r"  bone="shin_r"  tendon="ankle_r"         action="flex"   radius="0.03"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="gastrocnemius_r"      bone="shin_r"  tendon="ankle_r"         action="extend" radius="0.05"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="tibialis_posterior_r" bone="shin_r"  tendon="subtalar_r"      action="flex"   radius="0.02"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="peroneus_longus_r"    bone="shin_r"  tendon="subtalar_r"      action="extend" radius="0.02"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
</skeleton>
