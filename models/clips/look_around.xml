<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/human.xml: the head turns to look left, then right; loops every 5 s.

  0.0-1.0 s  turn left 70 deg: the neck turns 35 (sternocleidomastoid_r, 0.875 of its 40) and the
             head 35 more at the atlas (obliquus_capitis_l, 0.875); the chest follows 10 deg
             (external_oblique_r 0.286) and the head tips up 10 deg to look.
  1.0-1.6 s  hold.   1.6-3.0 s  turn through the middle to 70 deg right (the other side's muscles).
  3.0-3.6 s  hold.   3.6-4.6 s  back to the front; rest to 5.0 s.
-->
<animation name="look_around" duration="5" loop="true">
  <!-- to the left, 0-1.6 s -->
  <track muscle="sternocleidomastoid_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.875"/>
    <key time="1.6" value="0.875"/>
    <key time="2.3" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="obliquus_capitis_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.875"/>
    <key time="1.6" value="0.875"/>
    <key time="2.3" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="external_oblique_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.286"/>
    <key time="1.6" value="0.286"/>
    <key time="2.3" value="0"/>
    <key time="5" value="0"/>
  </track>
  <!-- to the right, 1.6-4.6 s -->
  <track muscle="sternocleidomastoid_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="2.3" value="0"/>
    <key time="3" value="0.875"/>
    <key time="3.6" value="0.875"/>
    <key time="4.6" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="obliquus_capitis_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="2.3" value="0"/>
    <key time="3" value="0.875"/>
    <key time="3.6" value="0.875"/>
    <key time="4.6" value="0"/>
    <key time="5" value="0"/>
  </track>
  <track muscle="external_oblique_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="2.3" value="0"/>
    <key time="3" value="0.286"/>
    <key time="3.6" value="0.286"/>
    <key time="4.6" value="0"/>
    <key time="5" value="0"/>
  </track>
  <!-- a look up while turned to either side -->
  <track muscle="semispinalis_capitis" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="1" value="0.5"/>
    <key time="1.6" value="0.5"/>
    <key time="2.3" value="0"/>
    <key time="3" value="0.5"/>
    <key time="3.6" value="0.5"/>
    <key time="4.6" value="0"/>
    <key time="5" value="0"/>
  </track>
</animation>
