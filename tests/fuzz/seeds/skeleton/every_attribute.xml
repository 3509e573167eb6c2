<skeleton name="s" version="1">
  <bone id="a" start="0 0 0" end="0 1 0" radius="0.1"/>
  <bone id="b" parent="a" end="0 2 0"/>
  <tendon id="t" start="a" end="b" axis="1 0 0" min_angle="-30" max_angle="120" origin="0.25" insertion="0.75"/>
  <muscle id="m" bone="a" tendon="t" action="flex" radius="0.05" bulge="1.5" activation_time="0.1" deactivation_time="0.2"/>
  <muscle id="n" bone="a" tendon="t" action="extend"/>
</skeleton>
