<?xml version="1.0"?>
<!-- A skeleton, though this comment names a <scene> before its root. -->
<skeleton name="stick" version="1">
  <bone id="stick" start="0 0 0" end="1 0 0"/>
</skeleton>
