<skeleton name="x" version="1">
  <bone id="a" start="0 0 0" end="0 1 0"/>
  <bone id="b" parent="a" end="0 2 0" lenght="1"/>
</skeleton>
