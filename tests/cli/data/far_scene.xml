<scene name="far" version="1" duration="0.1">
  <character id="v" model="../../../models/arm.xml" translate="1e308 0 0"/>
</scene>
