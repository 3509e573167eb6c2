<skeleton name="broken" version="1">
  <!-- Three independent mistakes; validate must report each of them. -->
  <bone id="root" start="0 0 0" end="0 1 0"/>
  <bone id="a" parent="root" end="0 x 0"/>
  <bone id="b" parnet="root" end="0 2 0"/>
  <muscel id="m"/>
</skeleton>
