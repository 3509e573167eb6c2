<!-- issue 19: a 0.4 kg ball at 1000 m/s aimed at a standing human stopped the run within the
     first step with a non-finite value. -->
<scene name="bullet" version="1">
  <character id="h" model="../human.xml" translate="0 0.02 0"/>
  <projectile shape="sphere" radius="0.05" mass="0.4" position="0 1.3 1" velocity="0 0 -1000"/>
</scene>
