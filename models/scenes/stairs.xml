<?xml version="1.0" encoding="UTF-8"?>
<!--
  sinew bundled scene: a stairs tumble. A nearly limp character (tone 0.1) stumbles forward at
  2.5 m/s (a running trip) at the top of a flight of six 0.2 m steps, 0.3 m deep, going down in
  +z, and tumbles down it, colliding with itself as well as with the steps. (At a walking 1.5
  m/s, a body may slide to rest on its back along the lower steps instead, with either solver.)
-->
<scene name="stairs" version="1" duration="4" self_collision="true">
  <box center="0 0.6 -0.5" half="1 0.6 0.5"/>
  <box center="0 0.5 0.15" half="1 0.5 0.15"/>
  <box center="0 0.4 0.45" half="1 0.4 0.15"/>
  <box center="0 0.3 0.75" half="1 0.3 0.15"/>
  <box center="0 0.2 1.05" half="1 0.2 0.15"/>
  <box center="0 0.1 1.35" half="1 0.1 0.15"/>
  <character id="faller" model="../human.xml" translate="0 1.23 -0.25" velocity="0 0 2.5" tone="0.1"/>
</scene>
