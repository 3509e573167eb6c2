<?xml version="1.0" encoding="UTF-8"?>
<!-- A scene that truly runs away: the largest accepted hit (1e6 N s) on a forearm sends it far
     past max_speed; the report names the character's element (line 5) and the bone. -->
<scene name="runaway" version="1" duration="0.1">
  <character id="victim" model="../../../models/human.xml" translate="0 0.03 0"/>
  <hit time="0.01" character="victim" bone="forearm_l" impulse="1000000 0 0"/>
</scene>
