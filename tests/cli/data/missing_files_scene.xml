<scene name="missing" version="1">
  <character id="a" model="no_such_model.xml"/>
  <character id="b" model="../../../models/arm.xml" clip="no_such_clip.xml"/>
</scene>
