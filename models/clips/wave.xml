<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: a friendly wave with the left hand, looping every 5 s.

  0.0-0.8 s  raise: the left arm goes out to the side and up (shoulder abduction 100 deg,
             deltoid_l 0.588) a little forward (flexion 20, anterior_deltoid_l 0.118),
             turned outward 80 deg (infraspinatus_l 0.889) so that the elbow, bent to
             90 deg (biceps_l 0.421), holds the forearm upright, palm forward.
  1.0-3.4 s  wave three times: the forearm sways from side to side (elbow 70 to 110 deg) and
             turns the hand to and fro with it, pronator_teres_l (0.6: 48 deg) and supinator_l
             (0.55: 47 deg) in turn, while the wrist flicks (radial and ulnar deviation).
  3.4-4.4 s  lower the arm, then rest until 5.0 s, so that the loop joins up.

  Values are contraction commands. A swing or twist turns linearly with its command (angle =
  command x its limit); the elbow is a bend (the law of cosines), so its command is computed
  from the wanted angle.
-->
<animation name="wave" duration="5" loop="true">
  <!-- raise and hold the left arm: out to the side, a little forward, turned outward -->
  <track muscle="deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0.588"/>
    <key time="3.4" value="0.588"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="anterior_deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0.118"/>
    <key time="3.4" value="0.118"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="infraspinatus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0.889"/>
    <key time="3.4" value="0.889"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="biceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0.421"/>
    <key time="1" value="0.421"/>
    <key time="1.2" value="0.614"/>
    <key time="1.6" value="0.258"/>
    <key time="2" value="0.614"/>
    <key time="2.4" value="0.258"/>
    <key time="2.8" value="0.614"/>
    <key time="3.2" value="0.258"/>
    <key time="3.4" value="0.421"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <!-- the wave: the forearm turns the palm to and fro -->
  <track muscle="pronator_teres_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0.6"/>
    <key time="1.6" value="0"/>
    <key time="2" value="0.6"/>
    <key time="2.4" value="0"/>
    <key time="2.8" value="0.6"/>
    <key time="3.2" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="supinator_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1.2" value="0"/>
    <key time="1.6" value="0.55"/>
    <key time="2" value="0"/>
    <key time="2.4" value="0.55"/>
    <key time="2.8" value="0"/>
    <key time="3.2" value="0.55"/>
    <key time="3.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="flexor_carpi_radialis_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0.8"/>
    <key time="1.6" value="0"/>
    <key time="2" value="0.8"/>
    <key time="2.4" value="0"/>
    <key time="2.8" value="0.8"/>
    <key time="3.2" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="flexor_carpi_ulnaris_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1.2" value="0"/>
    <key time="1.6" value="0.6"/>
    <key time="2" value="0"/>
    <key time="2.4" value="0.6"/>
    <key time="2.8" value="0"/>
    <key time="3.2" value="0.6"/>
    <key time="3.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <!-- the head turns a little toward the hand -->
  <track muscle="obliquus_capitis_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0.375"/>
    <key time="3.4" value="0.375"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
</animation>
