<?xml version="1.0" encoding="UTF-8"?>
<!-- The fuzz targets' clip for models/arm.xml (the script target's session plays it): a curl and
     back every 2 s, the triceps easing the return. -->
<animation name="arm_curl" loop="true" duration="2">
  <track muscle="biceps" interpolation="smooth">
    <key time="0" value="0"/><key time="0.8" value="0.9"/><key time="1.2" value="0.9"/><key time="2" value="0"/>
  </track>
  <track muscle="triceps" interpolation="linear">
    <key time="1" value="0"/><key time="1.5" value="0.4"/><key time="2" value="0"/>
  </track>
</animation>
