<!-- issue 19: a radius of 1e-200 and a mass of 4.9e-324 validated and then ran away on landing. -->
<scene name="tiny" version="1">
  <projectile shape="sphere" radius="1e-200" mass="1" position="0 1 0"/>
  <projectile shape="sphere" radius="0.1" mass="4.9e-324" position="1 1 0"/>
  <projectile shape="box" half="1e-200 0.1 0.1" mass="1" position="2 1 0"/>
</scene>
