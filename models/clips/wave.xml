<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: a friendly wave with the left arm, looping every 5 s.

  0.0-0.8 s  raise: shoulder_flexion_l to 155 deg of flexion (theta 25; the arm points up and
             20 deg forward of vertical, the hand well above the head) with the elbow at 150 deg
             and the hand in line with the forearm (wrist extensors).
  1.0-3.4 s  wave three times: the whole arm sways about 15 deg to each side on the frontal-plane
             shoulder_abduction_l hinge (pectoralis_l tilts the raised arm outward, deltoid_l tilts
             it in toward the head) while the elbow beats between 130 and 160 deg.
  3.4-4.4 s  lower the arm, then rest until 5.0 s, so that the loop joins up. A nearly
             straight joint is sensitive to the last few percent of activation, so latissimus_l
             (the antagonist) gently pulls the arm home while anterior_deltoid_l lets go.

  Values are contraction commands: each moves its tendon's length linearly from rest toward its
  limit, so they are computed from the wanted angles (shoulder 0.947 = theta 25; elbow
  0.044 / 0.130 / 0.016 = 150 / 130 / 160 deg; sway 0.645 / 0.403 = +-20 deg, which activation lag
  and the antagonist's slower release turn into about +-15 deg).
  Near a straight joint small values already give large angles.
-->
<animation name="wave" duration="5" loop="true">
  <!-- raise and hold the left arm (shoulder flexion) -->
  <track muscle="anterior_deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0.947"/>
    <key time="3.4" value="0.947"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <!-- the antagonist pulls the arm the last bit of the way down while the flexor lets go -->
  <track muscle="latissimus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="4.3" value="0"/>
    <key time="4.7" value="0.02"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="wrist_extensors_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="1"/>
    <key time="3.4" value="1"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <!-- elbow: bent while raised, beating during the wave -->
  <track muscle="biceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.8" value="0.044"/>
    <key time="1" value="0.044"/>
    <key time="1.2" value="0.13"/>
    <key time="1.6" value="0.016"/>
    <key time="2" value="0.13"/>
    <key time="2.4" value="0.016"/>
    <key time="2.8" value="0.13"/>
    <key time="3.2" value="0.016"/>
    <key time="3.4" value="0.044"/>
    <key time="4.4" value="0"/>
    <key time="5" value="0"/>
  </track>
  <!-- side-to-side sway of the raised arm on the abduction hinge -->
  <track muscle="pectoralis_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0"/>
    <key time="1.2" value="0.645"/>
    <key time="1.6" value="0"/>
    <key time="2" value="0.645"/>
    <key time="2.4" value="0"/>
    <key time="2.8" value="0.645"/>
    <key time="3.2" value="0"/>
  </track>
  <track muscle="deltoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1.2" value="0"/>
    <key time="1.6" value="0.403"/>
    <key time="2" value="0"/>
    <key time="2.4" value="0.403"/>
    <key time="2.8" value="0"/>
    <key time="3.2" value="0.403"/>
    <key time="3.4" value="0"/>
  </track>
</animation>
