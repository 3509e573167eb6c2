# Blender imports sinew's .glb and .bvh exports and finds the skeleton's bone names and, at several
# frames, what `sinew pose` reports for the same play times: bone heads (the joints) and each
# bone's rotation (composed from the pose JSON's rotations relative to the parents) in both, leaf
# bone ends in the BVH, muscle centres and radii in the glTF.
#   blender -b --factory-startup --python-exit-code 3 --python blender_check.py -- \
#       SINEW MODEL.xml CLIP.xml OUT_DIR [BODY OPTIONS...]
# or, for a physics scene, its first character against what `sinew simulate` reports:
#       SINEW SCENE.xml --scene OUT_DIR
import builtins
import json
import os
import subprocess
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool, gone from numpy 1.24

import bpy
from io_anim_bvh import import_bvh
from mathutils import Matrix, Quaternion

TOL = 1e-4  # world units
FPS = 24    # Blender's default frame rate, so frames land on whole numbers

argv = sys.argv[sys.argv.index("--") + 1:]
sinew, model, clip, out = argv[:4]
body = argv[4:]
scene = clip == "--scene"
os.makedirs(out, exist_ok=True)
failures = []


def run(*args):
    return subprocess.run([sinew, *args], check=True, capture_output=True, text=True).stdout


def to_yup(v):
    # Both importers turn glTF's and BVH's +Y up into Blender's +Z up: (x, y, z) -> (x, -z, y).
    return (v[0], v[2], -v[1])


def distance(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


def expect_heads(label, arm, bones, leaf_tails=False):
    """Bone names, and heads at sinew's bone starts; with leaf_tails, leaf bones' tails at their ends
    (the BVH importer puts a leaf's tail at its End Site)."""
    names = sorted(b.name for b in arm.pose.bones)
    want = sorted(b["id"] for b in bones)
    if names != want:
        failures.append(f"{label}: bone names {names} != {want}")
        return
    worst = 0.0
    for b in bones:
        pb = arm.pose.bones[b["id"]]
        checks = [("head", pb.head, b["start"])]
        if leaf_tails and not pb.children:
            checks.append(("tail", pb.tail, b["end"]))
        for what, got, expected in checks:
            got = to_yup(arm.matrix_world @ got)
            d = distance(got, expected)
            worst = max(worst, d)
            if d > TOL:
                failures.append(f"{label}: {b['id']} {what} {tuple(got)} != {expected}")
    print(f"{label}: {len(bones)} bones, worst error {worst:.2e}")


def world_rotations(bones):
    """Each bone's world rotation from its rest direction: the product of the pose JSON's
    rotations (w, x, y, z, each relative to the parent) from the root down."""
    world = {}
    for b in bones:  # parents first
        q = Quaternion(b["rotation"])
        world[b["id"]] = q if b["parent"] is None else world[b["parent"]] @ q
    return world


def expect_rotations(label, arm, bones, rest_is_posed_root):
    """Each pose bone's turn from its rest in the world against sinew's: W_b, or for the glTF,
    whose rest (bind) pose already carries the body rotation of the root, W_b times the inverse of
    the root's. Both importers turn Y up into Z up: a rotation M becomes C M C^-1."""
    world = world_rotations(bones)
    root = next(b for b in bones if b["parent"] is None)["id"]
    c = Matrix(((1, 0, 0), (0, 0, -1), (0, 1, 0)))
    worst = 0.0
    for b in bones:
        pb = arm.pose.bones[b["id"]]
        # The glTF importer keeps the body scale in the pose, not the bind: the joints' positions
        # check the scale, so only the turn is compared here.
        d = (arm.matrix_world @ pb.matrix @ pb.bone.matrix_local.inverted() @ arm.matrix_world.inverted()).to_3x3()
        d = d.normalized()
        w = world[b["id"]] @ world[root].inverted() if rest_is_posed_root else world[b["id"]]
        want = c @ w.to_matrix() @ c.transposed()
        err = max(abs(d[i][j] - want[i][j]) for i in range(3) for j in range(3))
        worst = max(worst, err)
        if err > TOL:
            failures.append(f"{label}: {b['id']} turns {[list(r) for r in d]} != {[list(r) for r in want]}")
    print(f"{label}: {len(bones)} bone rotations, worst matrix error {worst:.2e}")


def expect_muscles(label, muscles):
    """Each muscle object's world matrix: translation at the ellipsoid's centre, and axes as long
    as its radii (the importer reorders axes for Z up, so the lengths are compared sorted)."""
    worst = 0.0
    for m in muscles:
        obj = bpy.data.objects.get(m["id"])
        if obj is None or obj.type != "MESH":
            failures.append(f"{label}: no mesh object named {m['id']}")
            continue
        w = obj.matrix_world
        lengths = sorted(w.col[i].to_3d().length for i in range(3))
        d = max(distance(to_yup(w.translation), m["center"]), distance(lengths, sorted(m["radii"])))
        worst = max(worst, d)
        if d > TOL:
            failures.append(f"{label}: muscle {m['id']} centre {tuple(to_yup(w.translation))} radii {lengths}"
                            f" != {m['center']} {m['radii']}")
    print(f"{label}: {len(muscles)} muscles, worst centre/radius error {worst:.2e}")


def sinew_pose(t):
    if scene:
        return json.loads(run("simulate", model, "--time", repr(t)))["characters"][0]
    return json.loads(run("pose", model, "--animation", clip, "--fps", str(FPS), "--time", repr(t), *body))


def reset():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = FPS
    bpy.context.scene.render.fps_base = 1.0


end = 1.0
frames = int(end * FPS) + 1
samples = [0, frames // 3, frames // 2, frames - 1]
poses = {k: sinew_pose(k / FPS) for k in samples}
# The clip must move the bones between the sampled frames, or matching heads would prove little.
motion = max(abs(a - b) for k in samples for ba, bb in zip(poses[0]["bones"], poses[k]["bones"]) for a, b in zip(ba["start"], bb["start"]))
print(f"sinew pose: the heads move up to {motion:.3f} between the sampled frames")
if motion < 10 * TOL:
    failures.append(f"the clip barely moves ({motion}): pick a clip and times with motion")
bulge = max(abs(a["radii"][1] - b["radii"][1]) for k in samples
            for a, b in zip(poses[0]["muscles"], poses[k]["muscles"]))
print(f"sinew pose: muscle radii change up to {bulge:.4f} between the sampled frames")
# The bundled scenes hold their muscle commands from the start (contracted muscles, bulged but
# steady), so only clips must show a bulge changing.
if bulge < 10 * TOL and not scene:
    failures.append(f"no muscle bulges ({bulge}): pick a clip and times where muscles work")
glb, bvh = os.path.join(out, "check.glb"), os.path.join(out, "check.bvh")
for path in (glb, bvh):
    source = [] if scene else ["--animation", clip]
    run("export", model, *source, "--fps", str(FPS), "--start", "0", "--end", repr(end), *body, "-o", path)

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
        expect_heads(f"glb frame {k}", arms[0], poses[k]["bones"])
        expect_muscles(f"glb frame {k}", poses[k]["muscles"])
        if not scene:  # a scene's ragdoll root turns, and its rest is another frame's
            expect_rotations(f"glb frame {k}", arms[0], poses[k]["bones"], rest_is_posed_root=True)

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
        expect_heads(f"bvh frame {k}", arms[0], poses[k]["bones"], leaf_tails=True)
        if not scene:  # a scene's frames hold its joints to about 1e-4 already (the heads' bound)
            expect_rotations(f"bvh frame {k}", arms[0], poses[k]["bones"], rest_is_posed_root=False)

for f in failures:
    print("FAIL:", f)
if failures:
    sys.exit(1)
print("blender: glb and bvh match sinew pose")
