<!-- Valid, and would run for days: 1000 substeps of 100 passes a step for an hour, a human. -->
<scene name="huge_passes" version="1" duration="3600" substeps="1000" iterations="100" solver="xpbd">
  <character id="victim" model="../../../models/human.xml" translate="0 1 0"/>
</scene>
