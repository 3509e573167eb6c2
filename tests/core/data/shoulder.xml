<skeleton name="shoulder" version="1">
<bone id="clavicle" start="0 1.4 0" end="0.2 1.4 0"/>
<bone id="arm" parent="clavicle" end="0.2 1.1 0"/>
<tendon id="abduction" start="clavicle" end="arm" min_angle="30" max_angle="180" cone="100"/>
<tendon id="flexion" start="clavicle" end="arm" kind="swing" axis="1 0 0" min_angle="-60" max_angle="170"/>
<tendon id="rotation" start="clavicle" end="arm" kind="twist" min_angle="-80" max_angle="80"/>
<muscle id="adductor" bone="clavicle" tendon="abduction"/>
<muscle id="deltoid" bone="clavicle" tendon="abduction" action="extend"/>
<muscle id="front" bone="arm" tendon="flexion"/>
<muscle id="back" bone="arm" tendon="flexion" action="extend"/>
<muscle id="inward" bone="arm" tendon="rotation"/>
<muscle id="outward" bone="arm" tendon="rotation" action="extend"/>
</skeleton>
