#!/usr/bin/env python3
"""MuJoCo's mj_kinematics, given the local rotations `sinew pose` reports, puts every bone where
sinew does (issue 20's cross-check; tests/mujoco/CMakeLists.txt runs it).

The MJCF is built from the rig as `sinew pose --steps 0` reports its compiled rest pose: a body
for each bone at its start, relative to its parent's start (times the body scale), with an
identity rest frame, a site at its end, and a ball joint (a free joint for a root). Each random
pose (random muscle commands and body transform) sets each joint's qpos to the bone's reported
"rotation" (w, x, y, z; a root's free joint also its reported start), runs mj_kinematics and
compares MuJoCo's body positions and end sites with the reported starts and ends: within 1e-6
of the model's size (its rest pose's bounding-box diagonal, times the body scale).
  check_kinematics.py SINEW MODEL.xml [--poses N] [--seed S]
Exits 1 on any failure; there is no skip: without MuJoCo it fails.
"""
import argparse
import json
import math
import random
import subprocess
import sys

import mujoco  # no MuJoCo is a failure (ImportError), never a skip
import numpy as np

REL_TOL = 1e-6


def sinew_pose(sinew, model, *args):
    out = subprocess.run([sinew, "pose", model, *args], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def make_mjcf(rest, scale):
    """The MJCF of the rest pose (model units) at body scale `scale`."""
    bones = rest["bones"]
    index = {b["id"]: i for i, b in enumerate(bones)}
    children = {i: [] for i in range(len(bones))}
    for i, b in enumerate(bones):
        if b["parent"] is not None:
            children[index[b["parent"]]].append(i)
    f = lambda v: " ".join(repr(float(x)) for x in v)
    lines = ['<mujoco model="sinew_crosscheck">', "  <worldbody>"]

    def emit(i, depth):
        b = bones[i]
        if b["parent"] is None:
            pos = [0.0, 0.0, 0.0]
        else:
            p = bones[index[b["parent"]]]
            pos = [scale * (b["start"][k] - p["start"][k]) for k in range(3)]
        tip = [scale * (b["end"][k] - b["start"][k]) for k in range(3)]
        pad = "  " * depth
        lines.append(f'{pad}<body name="{b["id"]}" pos="{f(pos)}" quat="1 0 0 0">')
        kind = "free" if b["parent"] is None else "ball"
        lines.append(f'{pad}  <joint name="{b["id"]}" type="{kind}"/>')
        lines.append(f'{pad}  <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>')
        lines.append(f'{pad}  <site name="{b["id"]}_end" pos="{f(tip)}"/>')
        for c in children[i]:
            emit(c, depth + 1)
        lines.append(f"{pad}</body>")

    for i, b in enumerate(bones):
        if b["parent"] is None:
            emit(i, 2)
    lines += ["  </worldbody>", "</mujoco>", ""]
    return "\n".join(lines)


def size_of(rest):
    pts = np.array([p for b in rest["bones"] for p in (b["start"], b["end"])])
    return float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sinew")
    ap.add_argument("model")
    ap.add_argument("--poses", type=int, default=40)
    ap.add_argument("--seed", type=int, default=20)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    rest = sinew_pose(args.sinew, args.model, "--steps", "0")
    muscles = [m["id"] for m in rest["muscles"]]
    size = size_of(rest)
    failures = []
    worst = 0.0
    turned = {t["id"]: 0.0 for t in rest["tendons"]}  # the largest turn from rest each dof made
    kinds = sorted({t["kind"] for t in rest["tendons"]})
    models = {}
    for k in range(args.poses):
        sets = [f"{m}={rng.random():.6f}" for m in muscles if rng.random() < 0.8]
        scale = 1.0 if k % 2 == 0 else rng.uniform(0.5, 2.0)
        axis = [rng.gauss(0, 1) for _ in range(3)]
        body = [] if k == 0 else [
            "--translate", ",".join(f"{rng.uniform(-2, 2):.6f}" for _ in range(3)),
            "--rotate", ",".join(f"{x:.6f}" for x in axis) + f",{rng.uniform(-180, 180):.6f}",
            "--scale", repr(scale)]
        if k == 0:
            scale = 1.0
        args_k = [a for s in sets for a in ("--set", s)] + ["--steps", "1", "--dt", "2"] + body
        pose = sinew_pose(args.sinew, args.model, *args_k)
        if scale not in models:
            models[scale] = mujoco.MjModel.from_xml_string(make_mjcf(rest, scale))
        m = models[scale]
        d = mujoco.MjData(m)
        for i, b in enumerate(pose["bones"]):
            q = np.array(b["rotation"], dtype=float)
            if abs(np.linalg.norm(q) - 1.0) > 1e-12:
                failures.append(f"pose {k}: bone {b['id']} rotation {q} is not unit")
            j = m.joint(b["id"])
            adr = j.qposadr[0]
            if b["parent"] is None:
                d.qpos[adr:adr + 3] = b["start"]
                d.qpos[adr + 3:adr + 7] = q
            else:
                d.qpos[adr:adr + 4] = q
        mujoco.mj_kinematics(m, d)
        tol = REL_TOL * size * scale
        for b in pose["bones"]:
            got_start = d.body(b["id"]).xpos
            got_end = d.site(b["id"] + "_end").xpos
            for what, got, want in (("start", got_start, b["start"]), ("end", got_end, b["end"])):
                err = float(np.max(np.abs(np.array(got) - np.array(want))))
                worst = max(worst, err / (size * scale))
                if err > tol:
                    failures.append(f"pose {k}: bone {b['id']} {what} MuJoCo {[float(x) for x in got]} sinew {want} "
                                    f"({err:.3g} > {tol:.3g})")
        for t, r in zip(pose["tendons"], rest["tendons"]):
            turned[t["id"]] = max(turned[t["id"]], abs(t["angle"] - r["angle"]))
    # The random commands must move every degree of freedom, or matching would prove little.
    for tid, deg in turned.items():
        if deg < 5.0:
            failures.append(f"tendon {tid} turned at most {deg:.2f} degrees over the poses: "
                            "the poses do not exercise it")
    for f in failures[:40]:
        print("FAIL:", f)
    if failures:
        print(f"{len(failures)} failures")
        return 1
    print(f"mujoco {mujoco.__version__}: {len(pose['bones'])} bones in {args.poses} random poses of "
          f"'{rest['skeleton']}' (kinds {', '.join(kinds)}) within {worst:.2e} of the model's size "
          f"(tolerance {REL_TOL:g}); every degree of freedom turned at least "
          f"{min(turned.values()):.1f} degrees")
    return 0


if __name__ == "__main__":
    sys.exit(main())
