<scene version="1">
  <box center="0 1 0" half="1 -1 1"/>
  <character id="a" model="../../../models/human.xml"/>
  <hit time="0.5" character="a" bone="chset" impulse="0 0 1"/>
  <projectile shape="cube" mass="1" position="0 1 0"/>
</scene>
