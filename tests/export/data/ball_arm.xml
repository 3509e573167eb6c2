<!-- A torso, a rigid head and a left arm whose joints carry every kind of degree of freedom:
     a shoulder with a bend, a swing and a twist held in a cone, an elbow that bends and a forearm
     that twists, a wrist that bends and swings in a cone. The exports' and the MuJoCo
     cross-check's ball-jointed rig (tests/export, tests/mujoco, tests/cli). -->
<skeleton name="ball_arm" version="1">
  <bone id="torso" start="0 1.0 0" end="0 1.4 0"/>
  <bone id="head" parent="torso" end="0 1.65 0.02"/>
  <bone id="clavicle" parent="torso" end="0.2 1.4 0"/>
  <bone id="upper_arm" parent="clavicle" end="0.2 1.1 0"/>
  <bone id="forearm" parent="upper_arm" end="0.2 0.85 0.03"/>
  <bone id="hand" parent="forearm" end="0.2 0.75 0.06"/>
  <tendon id="shoulder_abduction" start="clavicle" end="upper_arm" min_angle="20" max_angle="180" cone="120"/>
  <tendon id="shoulder_flexion" start="clavicle" end="upper_arm" kind="swing" axis="-1 0 0" min_angle="-60" max_angle="170"/>
  <tendon id="shoulder_rotation" start="clavicle" end="upper_arm" kind="twist" min_angle="-80" max_angle="80"/>
  <tendon id="elbow" start="upper_arm" end="forearm" min_angle="35" max_angle="180"/>
  <tendon id="pronation" start="upper_arm" end="forearm" kind="twist" min_angle="-80" max_angle="80"/>
  <tendon id="wrist_flexion" start="forearm" end="hand" min_angle="100" max_angle="180" cone="50"/>
  <tendon id="wrist_deviation" start="forearm" end="hand" kind="swing" axis="0 0 1" min_angle="-30" max_angle="40"/>
  <muscle id="deltoid" bone="upper_arm" tendon="shoulder_abduction" action="extend" radius="0.045"/>
  <muscle id="latissimus" bone="upper_arm" tendon="shoulder_abduction" action="flex" radius="0.04"/>
  <muscle id="pectoralis" bone="upper_arm" tendon="shoulder_flexion" action="flex" radius="0.04"/>
  <muscle id="posterior_deltoid" bone="upper_arm" tendon="shoulder_flexion" action="extend" radius="0.035"/>
  <muscle id="subscapularis" bone="upper_arm" tendon="shoulder_rotation" action="flex" radius="0.03"/>
  <muscle id="infraspinatus" bone="upper_arm" tendon="shoulder_rotation" action="extend" radius="0.03"/>
  <muscle id="biceps" bone="upper_arm" tendon="elbow" action="flex" radius="0.04"/>
  <muscle id="triceps" bone="upper_arm" tendon="elbow" action="extend" radius="0.04"/>
  <muscle id="pronator" bone="forearm" tendon="pronation" action="flex" radius="0.03"/>
  <muscle id="supinator" bone="forearm" tendon="pronation" action="extend" radius="0.03"/>
  <muscle id="wrist_flexor" bone="forearm" tendon="wrist_flexion" action="flex" radius="0.025"/>
  <muscle id="wrist_extensor" bone="forearm" tendon="wrist_flexion" action="extend" radius="0.025"/>
  <muscle id="radial_deviator" bone="hand" tendon="wrist_deviation" action="flex" radius="0.02"/>
  <muscle id="ulnar_deviator" bone="hand" tendon="wrist_deviation" action="extend" radius="0.02"/>
</skeleton>
