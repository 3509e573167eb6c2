<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled model: an adult human, 1.78 m tall, standing with feet on y = 0.

  Conventions (docs/format.md): Y up, right-handed, metres, degrees. The body faces +z, so its
  LEFT side is +x; bones and muscles ending in _l are on the left (+x), _r on the right (-x).
  Proportions follow standard anthropometric tables for a 1.78 m adult: hip joint 0.94 m,
  knee 0.49 m, ankle 0.08 m, shoulder joint 1.42 m, elbow 1.09 m, wrist 0.83 m, fingertips 0.66 m.

  Why there are short connector bones: a hinge always lies in the plane of its two bones when
  the rest pose is bent, and every joint here is a single hinge. A ball joint (shoulder, hip) is
  therefore split into two hinges joined by a short bone:
    clavicle -> shoulder      frontal plane (abduction / adduction), bent ~96 deg at rest
    shoulder -> upper_arm     sagittal plane (flexion raises the arm forward and up), straight
    hip -> hip_socket         frontal plane (abduction / adduction), bent ~138 deg at rest
    hip_socket -> thigh       sagittal plane (flexion raises the thigh forward), straight
  The chest -> clavicle joint has no tendon: it is rigid.

  Angles: theta is the angle at the joint between the parent bone (pointing back to its start)
  and the child bone; 180 is straight. A "flex" muscle drives theta down to min_angle, an
  "extend" muscle drives it up to max_angle. A hinge cannot pass through straight, so joints
  that are straight at rest (spine, neck, shoulder flexion, hip flexion) can only bend one way:
  their extensors act only against their flexors (they can't bend the joint past straight), which
  rules out e.g. hyperextension of the back or swinging the arm behind the body. The elbow, wrist
  and knee are slightly bent at rest (170, 170 and ~175 deg, a relaxed stance) so that their extensors
  have some travel of their own.

  Muscles are named after the main anatomical muscle group that performs the motion. Each muscle
  must sit on one of its tendon's two bones; muscles of the 3-4 cm connector bones are put on
  the neighbouring long bone so that their ellipsoids have a sensible shape.
  activation_time / deactivation_time are first-order time constants (s) of real muscle.
-->
<skeleton name="human" version="1">
  <!-- ============================ trunk ============================ -->
  <bone id="pelvis" start="0 0.98 0" end="0 1.04 0"/>  <!-- root: sacrum up to the lumbosacral joint -->
  <bone id="spine"  parent="pelvis" end="0 1.28 0"/>   <!-- lumbar spine -->
  <bone id="chest"  parent="spine"  end="0 1.44 0"/>   <!-- thoracic spine, up to the sternal notch -->
  <bone id="neck"   parent="chest"  end="0 1.56 0"/>   <!-- cervical spine, up to the skull base -->
  <bone id="head"   parent="neck"   end="0 1.78 0"/>   <!-- skull, up to the crown -->

  <!-- ============================ left arm (+x) ============================ -->
  <bone id="clavicle_l"  parent="chest"       end="0.18 1.42 0"/>
  <bone id="shoulder_l"  parent="clavicle_l"  end="0.18 1.38 0"/>  <!-- humeral head, 4 cm straight down -->
  <bone id="upper_arm_l" parent="shoulder_l"  end="0.18 1.09 0"/>  <!-- 0.29 m, straight down -->
  <!-- forearm 0.26 m tilted 10 deg forward (elbow 170 deg at rest, palms forward) -->
  <bone id="forearm_l"   parent="upper_arm_l" end="0.18 0.834 0.0451"/>
  <!-- hand 0.18 m, another 10 deg forward (wrist 170 deg at rest: a relaxed hand) -->
  <bone id="hand_l"      parent="forearm_l"   end="0.18 0.6648 0.1067"/>

  <!-- ============================ right arm (-x) ============================ -->
  <bone id="clavicle_r"  parent="chest"       end="-0.18 1.42 0"/>
  <bone id="shoulder_r"  parent="clavicle_r"  end="-0.18 1.38 0"/>
  <bone id="upper_arm_r" parent="shoulder_r"  end="-0.18 1.09 0"/>
  <bone id="forearm_r"   parent="upper_arm_r" end="-0.18 0.834 0.0451"/>
  <bone id="hand_r"      parent="forearm_r"   end="-0.18 0.6648 0.1067"/>

  <!-- ============================ left leg (+x) ============================ -->
  <bone id="hip_l"        parent="pelvis"       end="0.09 0.94 0"/>    <!-- pelvis to hip joint -->
  <bone id="hip_socket_l" parent="hip_l"        end="0.09 0.91 0"/>    <!-- femoral head, 3 cm down -->
  <bone id="thigh_l"      parent="hip_socket_l" end="0.09 0.49 0"/>    <!-- femur, 0.42 m down -->
  <!-- shin 0.41 m, 5 deg back from vertical (knee ~175 deg at rest: soft, not locked) -->
  <bone id="shin_l"       parent="thigh_l"      end="0.09 0.08 -0.036"/>
  <bone id="foot_l"       parent="shin_l"       end="0.09 0.02 0.16"/>  <!-- ankle to toe tips -->

  <!-- ============================ right leg (-x) ============================ -->
  <bone id="hip_r"        parent="pelvis"       end="-0.09 0.94 0"/>
  <bone id="hip_socket_r" parent="hip_r"        end="-0.09 0.91 0"/>
  <bone id="thigh_r"      parent="hip_socket_r" end="-0.09 0.49 0"/>
  <bone id="shin_r"       parent="thigh_r"      end="-0.09 0.08 -0.036"/>
  <bone id="foot_r"       parent="shin_r"       end="-0.09 0.02 0.16"/>

  <!-- ============================ trunk tendons ============================
       All four are straight at rest; axis +x makes flexion bend the upper body forward (+z).
       Flexion only: lumbar 50, thoracic 30, neck 45, head nod 25 deg. -->
  <tendon id="lumbar"         start="pelvis" end="spine" axis="1 0 0" min_angle="130" max_angle="180"/>
  <tendon id="thoracic"       start="spine"  end="chest" axis="1 0 0" min_angle="150" max_angle="180"/>
  <tendon id="cervical"       start="chest"  end="neck"  axis="1 0 0" min_angle="135" max_angle="180"/>
  <tendon id="craniocervical" start="neck"   end="head"  axis="1 0 0" min_angle="155" max_angle="180"/>

  <!-- ============================ arm tendons ============================
       shoulder_abduction: bent ~96 deg at rest, default axis (0 0 -1) on the left, (0 0 1) on the
         right, i.e. the frontal plane. "flex" adducts (arm toward the body), "extend" abducts
         (arm out to the side, horizontal at 180). Adduction 30 deg, abduction ~84 deg; raising
         the arm higher is done with shoulder_flexion. insertion="1": the 4 cm connector gets its
         whole length as a lever.
       shoulder_flexion: straight at rest, axis -x on both sides: flexion raises the arm forward
         and up, to 170 deg (arm overhead). origin="0" for the same lever reason.
       elbow: 170 deg at rest, default axis (-1 0 0): flexion brings the forearm forward and up,
         145 deg of flexion (min 35); the triceps straightens the last 10 deg.
       wrist: 170 deg at rest, default axis (-1 0 0): palmar flexion to 80 deg (min 100). -->
  <tendon id="shoulder_abduction_l" start="clavicle_l"  end="shoulder_l"  min_angle="66" max_angle="180" insertion="1"/>
  <tendon id="shoulder_flexion_l"   start="shoulder_l"  end="upper_arm_l" axis="-1 0 0" min_angle="10" max_angle="180" origin="0"/>
  <tendon id="elbow_l"              start="upper_arm_l" end="forearm_l"   min_angle="35" max_angle="180"/>
  <tendon id="wrist_l"              start="forearm_l"   end="hand_l"      min_angle="100" max_angle="180"/>

  <tendon id="shoulder_abduction_r" start="clavicle_r"  end="shoulder_r"  min_angle="66" max_angle="180" insertion="1"/>
  <tendon id="shoulder_flexion_r"   start="shoulder_r"  end="upper_arm_r" axis="-1 0 0" min_angle="10" max_angle="180" origin="0"/>
  <tendon id="elbow_r"              start="upper_arm_r" end="forearm_r"   min_angle="35" max_angle="180"/>
  <tendon id="wrist_r"              start="forearm_r"   end="hand_r"      min_angle="100" max_angle="180"/>

  <!-- ============================ leg tendons ============================
       hip_abduction: bent ~138 deg at rest, default axis (0 0 -1) left / (0 0 1) right: "flex"
         adducts 20 deg (min 118), "extend" abducts 42 deg (to straight, 180). insertion="1".
       hip_flexion: straight at rest, axis -x: flexion raises the thigh forward, 120 deg (min 60).
         origin="0".
       knee: ~175 deg at rest, default axis (1 0 0): flexion folds the shin backward (-z),
         140 deg from straight (min 40); the quadriceps locks it straight (180).
       ankle: ~102 deg at rest (the foot slopes from the ankle down to the toes), default axis
         (-1 0 0): "flex" is dorsiflexion (toes up) 20 deg (min 82), "extend" is plantarflexion
         (toes down) 50 deg (max 152). -->
  <tendon id="hip_abduction_l" start="hip_l"        end="hip_socket_l" min_angle="118" max_angle="180" insertion="1"/>
  <tendon id="hip_flexion_l"   start="hip_socket_l" end="thigh_l"      axis="-1 0 0" min_angle="60" max_angle="180" origin="0"/>
  <tendon id="knee_l"          start="thigh_l"      end="shin_l"       min_angle="40" max_angle="180"/>
  <tendon id="ankle_l"         start="shin_l"       end="foot_l"       min_angle="82" max_angle="152"/>

  <tendon id="hip_abduction_r" start="hip_r"        end="hip_socket_r" min_angle="118" max_angle="180" insertion="1"/>
  <tendon id="hip_flexion_r"   start="hip_socket_r" end="thigh_r"      axis="-1 0 0" min_angle="60" max_angle="180" origin="0"/>
  <tendon id="knee_r"          start="thigh_r"      end="shin_r"       min_angle="40" max_angle="180"/>
  <tendon id="ankle_r"         start="shin_r"       end="foot_r"       min_angle="82" max_angle="152"/>

  <!-- ============================ trunk muscles ============================
       Big, slow muscles that bulge little; their ellipsoids also give the trunk its volume. -->
  <muscle id="rectus_abdominis"     bone="spine" tendon="lumbar"         action="flex"   radius="0.11"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="erector_spinae"       bone="spine" tendon="lumbar"         action="extend" radius="0.09"  bulge="0.15" activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="obliques"             bone="chest" tendon="thoracic"       action="flex"   radius="0.13"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="longissimus"          bone="chest" tendon="thoracic"       action="extend" radius="0.11"  bulge="0.1"  activation_time="0.1"  deactivation_time="0.2"/>
  <muscle id="sternocleidomastoid"  bone="neck"  tendon="cervical"       action="flex"   radius="0.045" bulge="0.3"  activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="splenius"             bone="neck"  tendon="cervical"       action="extend" radius="0.05"  bulge="0.3"  activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="longus_capitis"       bone="neck"  tendon="craniocervical" action="flex"   radius="0.03"  bulge="0.3"  activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="semispinalis_capitis" bone="neck"  tendon="craniocervical" action="extend" radius="0.035" bulge="0.3"  activation_time="0.06" deactivation_time="0.12"/>

  <!-- ============================ left arm muscles ============================ -->
  <muscle id="pectoralis_l"       bone="clavicle_l"  tendon="shoulder_abduction_l" action="flex"   radius="0.05"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="deltoid_l"          bone="clavicle_l"  tendon="shoulder_abduction_l" action="extend" radius="0.045" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="anterior_deltoid_l" bone="upper_arm_l" tendon="shoulder_flexion_l"   action="flex"   radius="0.035" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="latissimus_l"       bone="upper_arm_l" tendon="shoulder_flexion_l"   action="extend" radius="0.03"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="biceps_l"           bone="upper_arm_l" tendon="elbow_l"              action="flex"   radius="0.04"  bulge="0.6" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="triceps_l"          bone="upper_arm_l" tendon="elbow_l"              action="extend" radius="0.042" bulge="0.4" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="wrist_flexors_l"    bone="forearm_l"   tendon="wrist_l"              action="flex"   radius="0.03"  bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="wrist_extensors_l"  bone="forearm_l"   tendon="wrist_l"              action="extend" radius="0.028" bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>

  <!-- ============================ right arm muscles ============================ -->
  <muscle id="pectoralis_r"       bone="clavicle_r"  tendon="shoulder_abduction_r" action="flex"   radius="0.05"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="deltoid_r"          bone="clavicle_r"  tendon="shoulder_abduction_r" action="extend" radius="0.045" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="anterior_deltoid_r" bone="upper_arm_r" tendon="shoulder_flexion_r"   action="flex"   radius="0.035" bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="latissimus_r"       bone="upper_arm_r" tendon="shoulder_flexion_r"   action="extend" radius="0.03"  bulge="0.4" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="biceps_r"           bone="upper_arm_r" tendon="elbow_r"              action="flex"   radius="0.04"  bulge="0.6" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="triceps_r"          bone="upper_arm_r" tendon="elbow_r"              action="extend" radius="0.042" bulge="0.4" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="wrist_flexors_r"    bone="forearm_r"   tendon="wrist_r"              action="flex"   radius="0.03"  bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>
  <muscle id="wrist_extensors_r"  bone="forearm_r"   tendon="wrist_r"              action="extend" radius="0.028" bulge="0.4" activation_time="0.05" deactivation_time="0.1"/>

  <!-- ============================ left leg muscles ============================ -->
  <muscle id="adductors_l"         bone="hip_l"   tendon="hip_abduction_l" action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_medius_l"    bone="hip_l"   tendon="hip_abduction_l" action="extend" radius="0.055" bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="iliopsoas_l"         bone="thigh_l" tendon="hip_flexion_l"   action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_maximus_l"   bone="thigh_l" tendon="hip_flexion_l"   action="extend" radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="hamstrings_l"        bone="thigh_l" tendon="knee_l"          action="flex"   radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="quadriceps_l"        bone="thigh_l" tendon="knee_l"          action="extend" radius="0.07"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="tibialis_anterior_l" bone="shin_l"  tendon="ankle_l"         action="flex"   radius="0.03"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="gastrocnemius_l"     bone="shin_l"  tendon="ankle_l"         action="extend" radius="0.05"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>

  <!-- ============================ right leg muscles ============================ -->
  <muscle id="adductors_r"         bone="hip_r"   tendon="hip_abduction_r" action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_medius_r"    bone="hip_r"   tendon="hip_abduction_r" action="extend" radius="0.055" bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="iliopsoas_r"         bone="thigh_r" tendon="hip_flexion_r"   action="flex"   radius="0.05"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="gluteus_maximus_r"   bone="thigh_r" tendon="hip_flexion_r"   action="extend" radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="hamstrings_r"        bone="thigh_r" tendon="knee_r"          action="flex"   radius="0.06"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="quadriceps_r"        bone="thigh_r" tendon="knee_r"          action="extend" radius="0.07"  bulge="0.3" activation_time="0.08" deactivation_time="0.15"/>
  <muscle id="tibialis_anterior_r" bone="shin_r"  tendon="ankle_r"         action="flex"   radius="0.03"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
  <muscle id="gastrocnemius_r"     bone="shin_r"  tendon="ankle_r"         action="extend" radius="0.05"  bulge="0.3" activation_time="0.06" deactivation_time="0.12"/>
</skeleton>
