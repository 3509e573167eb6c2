<!-- Valid, and would run for days: 100000 steps a second for an hour (the work cap refuses it). -->
<scene name="huge_rate" version="1" duration="3600" rate="100000">
  <projectile id="ball" shape="sphere" radius="0.1" mass="1" position="0 1 0"/>
</scene>
