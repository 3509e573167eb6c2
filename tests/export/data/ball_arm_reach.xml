<!-- The ball arm reaching: the shoulder swings forward and turns in, the forearm turns over and
     the wrist bends and deviates, so every degree of freedom moves (tests/export). -->
<animation name="ball_arm_reach" duration="1">
  <track muscle="pectoralis"><key time="0" value="0"/><key time="1" value="0.9"/></track>
  <track muscle="deltoid"><key time="0" value="0"/><key time="0.5" value="0.7"/><key time="1" value="0.3"/></track>
  <track muscle="subscapularis"><key time="0" value="0"/><key time="1" value="0.8"/></track>
  <track muscle="biceps"><key time="0" value="0"/><key time="0.6" value="0.8"/><key time="1" value="0.4"/></track>
  <track muscle="pronator"><key time="0" value="0"/><key time="1" value="1"/></track>
  <track muscle="wrist_flexor"><key time="0" value="0"/><key time="1" value="0.7"/></track>
  <track muscle="ulnar_deviator"><key time="0" value="0"/><key time="1" value="0.8"/></track>
</animation>
