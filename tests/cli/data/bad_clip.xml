<animation name="bad">
  <track muscle="biceps"><key time="1" value="0"/>
    <key time="0.5" value="1"/></track>
</animation>
