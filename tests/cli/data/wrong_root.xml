<?xml version="1.0"?>
<rig name="x"/>
