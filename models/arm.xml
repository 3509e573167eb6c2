<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled model: the paper's minimal example, an upper arm and a forearm joined at the
  elbow, with a biceps and a triceps. Y up, right-handed, metres, degrees; facing +z.

  The shoulder sits at the origin and the upper arm (root) hangs straight down. The forearm is
  tilted 10 degrees forward, so the elbow rests at 170 degrees: the paper starts from a fully
  straight arm, but a straight hinge can only bend one way, and the small rest bend gives the
  triceps 10 degrees of its own travel (a relaxed arm is never quite locked straight anyway).
  The axis is the one the bent rest pose implies (-normalize(u x v) = -x), written out for
  clarity: flexion swings the forearm forward (+z) and up.

  The muscles use the paper's behaviour: instant activation (time constants 0, the default) and
  the default bulge of 1 (radius doubles at full activation).
-->
<skeleton name="arm" version="1">
  <bone id="upper_arm" start="0 0 0" end="0 -0.30 0"/>
  <bone id="forearm" parent="upper_arm" end="0 -0.5659 0.0469"/>

  <!-- 145 degrees of flexion (min 35), full extension at 180; attached at the bone midpoints -->
  <tendon id="elbow" start="upper_arm" end="forearm" axis="-1 0 0" min_angle="35" max_angle="180"/>

  <muscle id="biceps"  bone="upper_arm" tendon="elbow" action="flex"   radius="0.04"/>
  <muscle id="triceps" bone="upper_arm" tendon="elbow" action="extend" radius="0.045"/>
</skeleton>
