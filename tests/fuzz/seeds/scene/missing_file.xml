<scene name="missing" version="1">
  <character id="a" model="no_such_file.xml"/>
  <character id="b" model="../arm.xml" clip="no_such_file.xml"/>
  <character id="c" model="../arm.xml" clip="../clips/kick.xml"/>
</scene>
