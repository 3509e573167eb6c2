# Renders a sinew .glb export as Blender imports it: Cycles on the CPU, so it runs headless with
# no GPU or display. Called by scripts/export-screenshot.sh.
#   blender -b --factory-startup --python-exit-code 3 --python blender_render_export.py -- IN.glb OUT.png
import math
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool, gone from numpy 1.24

import bpy

glb, png = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
bpy.ops.import_scene.gltf(filepath=glb)
scene.frame_set(0)

# A floor, a sun and a sky; the camera looks at the body from the front three-quarter view
# (sinew's +z front is Blender's -y after the importer's Y-up to Z-up turn).
bpy.ops.mesh.primitive_plane_add(size=20, location=(0, 0, 0))
floor = bpy.context.object
mat = bpy.data.materials.new("floor")
mat.use_nodes = True
mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.30, 0.31, 0.33, 1)
floor.data.materials.append(mat)
bpy.ops.object.light_add(type="SUN", rotation=(math.radians(40), math.radians(10), math.radians(30)))
bpy.context.object.data.energy = 3.0
world = bpy.data.worlds.new("sky")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.62, 0.70, 0.80, 1)
world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.8
scene.world = world

target = bpy.data.objects.new("target", None)
target.location = (0, 0, 0.92)
scene.collection.objects.link(target)
bpy.ops.object.camera_add(location=(2.05, -1.55, 1.3))
cam = bpy.context.object
cam.data.lens = 42
track = cam.constraints.new("TRACK_TO")
track.target = target
scene.camera = cam

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 48
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = 720, 720
scene.view_settings.view_transform = "Standard"  # the glTF colours as given, not Filmic's
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = png
bpy.ops.render.render(write_still=True)
