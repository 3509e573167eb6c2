<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew clip for models/dog.xml: a relaxed walk, one stride a second; loops.

  A four-beat lateral-sequence walk: left hind, left fore, right hind, right fore, a quarter stride
  apart. Each leg spends 62.5% of the stride in stance (its paw sweeping back under the body) and the
  rest in swing (stifle and hock, or elbow and carpus, fold to lift the paw, then reach forward).
  Targets are angles about each joint's rest angle (hip -12..+15, stifle -35..+5, hock -30..+10;
  shoulder -15..+16, elbow -40..+8, carpus -5..+32 deg), turned into flexor or extensor commands.
  The carpus "extend" side (carpal_flexors) folds the paw into line with the forearm during swing;
  see dog.xml for why those names look swapped.

  The tail is carried a little higher than at rest and wags about 20 deg each way twice a stride
  (tail_wag is a swing, linear in angle: a command of 0.5 is half its 40 deg limit);
  the head nods 6 deg with each forefoot strike. Roots never move, so the dog walks on the spot (a treadmill).
-->
<animation name="dog_walk" duration="1" loop="true">
  <!-- left hind leg: foot strike at 0 s, stance 0-0.625 s, swing until 0 s again -->
  <track muscle="iliopsoas_l" interpolation="smooth">
    <key time="0" value="0.225"/>
    <key time="0.25" value="0.053"/>
    <key time="0.5" value="0"/>
    <key time="0.625" value="0"/>
    <key time="0.75" value="0"/>
    <key time="0.875" value="0.225"/>
    <key time="1" value="0.225"/>
  </track>
  <track muscle="gluteals_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0.353"/>
    <key time="0.625" value="0.43"/>
    <key time="0.75" value="0"/>
    <key time="0.875" value="0"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="hamstrings_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.027"/>
    <key time="0.5" value="0"/>
    <key time="0.625" value="0.094"/>
    <key time="0.75" value="0.383"/>
    <key time="0.875" value="0.094"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="quadriceps_l" interpolation="smooth">
    <key time="0" value="0.172"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0.172"/>
    <key time="0.625" value="0"/>
    <key time="0.75" value="0"/>
    <key time="0.875" value="0"/>
    <key time="1" value="0.172"/>
  </track>
  <track muscle="cranial_tibial_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.024"/>
    <key time="0.5" value="0"/>
    <key time="0.625" value="0"/>
    <key time="0.75" value="0.29"/>
    <key time="0.875" value="0.084"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="gastrocnemius_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0.367"/>
    <key time="0.625" value="0"/>
    <key time="0.75" value="0"/>
    <key time="0.875" value="0"/>
    <key time="1" value="0"/>
  </track>
  <!-- left fore leg: foot strike at 0.25 s, stance 0.25-0.875 s, swing until 0.25 s again -->
  <track muscle="deltoideus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.125" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0.122"/>
    <key time="0.875" value="0.156"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="supraspinatus_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.125" value="0.585"/>
    <key time="0.25" value="0.555"/>
    <key time="0.5" value="0.126"/>
    <key time="0.75" value="0"/>
    <key time="0.875" value="0"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="biceps_l" interpolation="smooth">
    <key time="0" value="0.219"/>
    <key time="0.125" value="0.087"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0.01"/>
    <key time="0.75" value="0"/>
    <key time="0.875" value="0.116"/>
    <key time="1" value="0.219"/>
  </track>
  <track muscle="triceps_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.125" value="0"/>
    <key time="0.25" value="0.739"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0.492"/>
    <key time="0.875" value="0"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="carpal_extensors_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.125" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0.194"/>
    <key time="0.75" value="0.194"/>
    <key time="0.875" value="0"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="carpal_flexors_l" interpolation="smooth">
    <key time="0" value="0.997"/>
    <key time="0.125" value="0.656"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0"/>
    <key time="0.875" value="0.971"/>
    <key time="1" value="0.997"/>
  </track>
  <!-- right hind leg: foot strike at 0.5 s, stance 0.5-0.125 s, swing until 0.5 s again -->
  <track muscle="iliopsoas_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.125" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.375" value="0.225"/>
    <key time="0.5" value="0.225"/>
    <key time="0.75" value="0.053"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="gluteals_r" interpolation="smooth">
    <key time="0" value="0.353"/>
    <key time="0.125" value="0.43"/>
    <key time="0.25" value="0"/>
    <key time="0.375" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0.353"/>
  </track>
  <track muscle="hamstrings_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.125" value="0.094"/>
    <key time="0.25" value="0.383"/>
    <key time="0.375" value="0.094"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0.027"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="quadriceps_r" interpolation="smooth">
    <key time="0" value="0.172"/>
    <key time="0.125" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.375" value="0"/>
    <key time="0.5" value="0.172"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0.172"/>
  </track>
  <track muscle="cranial_tibial_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.125" value="0"/>
    <key time="0.25" value="0.29"/>
    <key time="0.375" value="0.084"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0.024"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="gastrocnemius_r" interpolation="smooth">
    <key time="0" value="0.367"/>
    <key time="0.125" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.375" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0.367"/>
  </track>
  <!-- right fore leg: foot strike at 0.75 s, stance 0.75-0.375 s, swing until 0.75 s again -->
  <track muscle="deltoideus_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.122"/>
    <key time="0.375" value="0.156"/>
    <key time="0.5" value="0"/>
    <key time="0.625" value="0"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="supraspinatus_r" interpolation="smooth">
    <key time="0" value="0.126"/>
    <key time="0.25" value="0"/>
    <key time="0.375" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.625" value="0.585"/>
    <key time="0.75" value="0.555"/>
    <key time="1" value="0.126"/>
  </track>
  <track muscle="biceps_r" interpolation="smooth">
    <key time="0" value="0.01"/>
    <key time="0.25" value="0"/>
    <key time="0.375" value="0.116"/>
    <key time="0.5" value="0.219"/>
    <key time="0.625" value="0.087"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0.01"/>
  </track>
  <track muscle="triceps_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.492"/>
    <key time="0.375" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.625" value="0"/>
    <key time="0.75" value="0.739"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="carpal_extensors_r" interpolation="smooth">
    <key time="0" value="0.194"/>
    <key time="0.25" value="0.194"/>
    <key time="0.375" value="0"/>
    <key time="0.5" value="0"/>
    <key time="0.625" value="0"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0.194"/>
  </track>
  <track muscle="carpal_flexors_r" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0"/>
    <key time="0.375" value="0.971"/>
    <key time="0.5" value="0.997"/>
    <key time="0.625" value="0.656"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0"/>
  </track>
  <!-- tail carried level and wagging twice a stride; the head nods with each forefoot strike -->
  <track muscle="tail_levator" interpolation="smooth">
    <key time="0" value="0.3"/>
    <key time="1" value="0.3"/>
  </track>
  <track muscle="tail_wag_l" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.5"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0.5"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="tail_wag_r" interpolation="smooth">
    <key time="0" value="0.5"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0.5"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0.5"/>
  </track>
  <track muscle="rectus_capitis_ventralis" interpolation="smooth">
    <key time="0" value="0"/>
    <key time="0.25" value="0.153"/>
    <key time="0.5" value="0"/>
    <key time="0.75" value="0.153"/>
    <key time="1" value="0"/>
  </track>
  <track muscle="rectus_capitis_dorsalis" interpolation="smooth">
    <key time="0" value="0.06"/>
    <key time="0.25" value="0"/>
    <key time="0.5" value="0.06"/>
    <key time="0.75" value="0"/>
    <key time="1" value="0.06"/>
  </track>
</animation>
