# Blender imports sinew's .glb and .bvh exports and finds the skeleton's bone names and, at several
# frames, the bone heads (joint positions) that `sinew pose` reports for the same play times.
#   blender -b --factory-startup --python-exit-code 3 --python blender_check.py -- \
#       SINEW MODEL.xml CLIP.xml OUT_DIR [BODY OPTIONS...]
import builtins
import json
import os
import subprocess
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool, gone from numpy 1.24

import bpy
from io_anim_bvh import import_bvh

TOL = 1e-4  # world units
FPS = 24    # Blender's default frame rate, so frames land on whole numbers

argv = sys.argv[sys.argv.index("--") + 1:]
sinew, model, clip, out = argv[:4]
body = argv[4:]
os.makedirs(out, exist_ok=True)
failures = []


def run(*args):
    return subprocess.run([sinew, *args], check=True, capture_output=True, text=True).stdout


def to_yup(v):
    # Both importers turn glTF's and BVH's +Y up into Blender's +Z up: (x, y, z) -> (x, -z, y).
    return (v[0], v[2], -v[1])


def expect_heads(label, arm, bones):
    names = sorted(b.name for b in arm.pose.bones)
    want = sorted(b["id"] for b in bones)
    if names != want:
        failures.append(f"{label}: bone names {names} != {want}")
        return
    worst = 0.0
    for b in bones:
        head = to_yup(arm.matrix_world @ arm.pose.bones[b["id"]].head)
        d = max(abs(h - s) for h, s in zip(head, b["start"]))
        worst = max(worst, d)
        if d > TOL:
            failures.append(f"{label}: {b['id']} head {tuple(head)} != {b['start']}")
    print(f"{label}: {len(bones)} bones, worst head error {worst:.2e}")


def sinew_pose(t):
    return json.loads(run("pose", model, "--animation", clip, "--fps", str(FPS), "--time", repr(t), *body))["bones"]


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = FPS
    bpy.context.scene.render.fps_base = 1.0


end = 1.0
frames = int(end * FPS) + 1
samples = [0, frames // 3, frames // 2, frames - 1]
poses = {k: sinew_pose(k / FPS) for k in samples}
# The clip must move the bones between the sampled frames, or matching heads would prove little.
motion = max(abs(a - b) for k in samples for ba, bb in zip(poses[0], poses[k]) for a, b in zip(ba["start"], bb["start"]))
print(f"sinew pose: the heads move up to {motion:.3f} between the sampled frames")
if motion < 100 * TOL:
    failures.append(f"the clip barely moves ({motion}): pick a clip and times with motion")
glb, bvh = os.path.join(out, "check.glb"), os.path.join(out, "check.bvh")
for path in (glb, bvh):
    run("export", model, "--animation", clip, "--fps", str(FPS), "--start", "0", "--end", repr(end), *body, "-o", path)

reset()
bpy.ops.import_scene.gltf(filepath=glb)
arms = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if len(arms) != 1:
    failures.append(f"glb: {len(arms)} armatures imported, expected 1")
else:
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    print(f"glb: {len(meshes)} muscle meshes")
    for k in samples:
        # The importer keys glTF time t at frame t * fps; frames start at 0 here.
        bpy.context.scene.frame_set(k)
        expect_heads(f"glb frame {k}", arms[0], poses[k])

reset()
# Blender 3.4's BVH importer opens with mode 'rU', which Python 3.11 refuses: drop the 'U'.
import_bvh.open = lambda f, mode="r", *a, **kw: builtins.open(f, mode.replace("U", ""), *a, **kw)
bpy.ops.import_anim.bvh(filepath=bvh, frame_start=1, use_fps_scale=False, rotate_mode="NATIVE")
arms = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if len(arms) != 1:
    failures.append(f"bvh: {len(arms)} armatures imported, expected 1")
else:
    for k in samples:
        bpy.context.scene.frame_set(1 + k)  # BVH frame k at Blender frame frame_start + k
        expect_heads(f"bvh frame {k}", arms[0], poses[k])

for f in failures:
    print("FAIL:", f)
if failures:
    sys.exit(1)
print("blender: glb and bvh match sinew pose")
