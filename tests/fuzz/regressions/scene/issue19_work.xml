<!-- issue 19: rate 100000 with 1000 substeps of 100 passes over 3600 s validated (the fuzz target
     reads it and does not step it: more than its work bound). -->
<scene name="work" version="1" rate="100000" substeps="1000" iterations="100" duration="3600">
  <character id="a" model="../arm.xml"/>
</scene>
