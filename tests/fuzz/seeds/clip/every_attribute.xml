<animation name="c" duration="2" loop="true">
  <track muscle="biceps" interpolation="smooth"><key time="0" value="0"/><key time="1" value="1"/></track>
  <track muscle="triceps" interpolation="step"><key time="0.5" value="0.5"/></track>
  <track muscle="biceps_l" interpolation="linear"><key time="0" value="1"/><key time="1.5" value="0"/></track>
</animation>
