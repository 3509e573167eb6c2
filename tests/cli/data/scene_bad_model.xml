<scene name="bad_model" version="1">
  <!-- The model named here has errors: validate reports them at the model's own lines. -->
  <character id="a" model="many_errors.xml"/>
  <character id="b" model="../../../models/arm.xml" clip="bad_clip.xml"/>
</scene>
