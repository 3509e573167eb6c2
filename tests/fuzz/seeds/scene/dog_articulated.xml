<scene name="dog" version="1" duration="0.5" solver="articulated">
  <character id="d" model="../dog.xml" translate="0 0.6 0" clip="../clips/dog_walk.xml" tone="1"/>
  <projectile shape="sphere" radius="0.05" mass="0.2" position="0 0.6 3" velocity="0 0 -60"/>
  <tone time="0" character="d" value="0" fade="0"/>
</scene>
