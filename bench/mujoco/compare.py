#!/usr/bin/env python3
"""MuJoCo's mj_kinematics against sinew's batch update, in one run (called by run.sh).

The MuJoCo model is the human's twin for kinematics, written from the same skeleton file the
sinew benchmark times (models/human.xml, or DIR/human.xml with --models DIR) into
build/mujoco/human_kinematics.xml: a body for each bone at its rest start, relative to its
parent's, and in it a hinge joint for each of its joint's degrees of freedom, in sinew's order
(bends and swings as written, then the twist), each about sinew's axis, so MuJoCo composes them
as sinew does; no joint where the joint is rigid.
  --models DIR   time DIR/human.xml (sinew_bench_batch's SINEW_BENCH_MODELS) instead of models/
  --bench PATH   the sinew_bench_batch to run (default build/release/bench/sinew_bench_batch)
  --json OUT     also write the figures as JSON
"""
import argparse
import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MJCF = os.path.join(ROOT, "build", "mujoco", "human_kinematics.xml")
BENCH = os.path.join(ROOT, "build", "release", "bench", "sinew_bench_batch")


def vec(s):
    return [float(x) for x in s.split()]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def square_to(a, v):
    """a made square to unit v, normalised."""
    return unit([a[i] - dot(a, v) * v[i] for i in range(3)])


def joint_axes(tendons, bones):
    """Each tendon's axis as docs/format.md ("Joints") settles it, in the rest pose (the tiny turn
    of a nearly straight joint's straightening left out: it moves no timing)."""
    axes = {}
    for t in tendons:
        s, e = bones[t.get("start")], bones[t.get("end")]
        v = unit(sub(e["end"], e["start"]))
        kind = t.get("kind", "bend")
        if kind == "twist":
            axes[t.get("id")] = v
        elif kind == "swing":
            axes[t.get("id")] = square_to(vec(t.get("axis")), v)
        else:
            u = unit(sub(s["start"], e["start"]))
            c = cross(u, v)
            given = t.get("axis")
            axes[t.get("id")] = square_to(vec(given), u) if given else unit([-x for x in c])
    return axes


def make_mjcf(human_xml):
    root = ET.parse(human_xml).getroot()
    bones = {}
    order = []
    for b in root.iter("bone"):
        parent = b.get("parent")
        start = vec(b.get("start")) if b.get("start") else bones[parent]["end"]
        bones[b.get("id")] = {"parent": parent, "start": start, "end": vec(b.get("end"))}
        order.append(b.get("id"))
    tendons = list(root.iter("tendon"))
    axes = joint_axes(tendons, bones)
    joints = {}  # bone: its joint's tendons in turning order (bends and swings, then the twist)
    for twist in (False, True):
        for t in tendons:
            if (t.get("kind") == "twist") == twist:
                joints.setdefault(t.get("end"), []).append(t)
    lines = ['<mujoco model="human_kinematics">',
             f'  <!-- Written by bench/mujoco/compare.py from {os.path.relpath(human_xml, ROOT)}. -->',
             '  <worldbody>']

    def emit(bid, depth):
        b = bones[bid]
        origin = bones[b["parent"]]["start"] if b["parent"] else [0.0, 0.0, 0.0]
        pos = sub(b["start"], origin)
        tip = sub(b["end"], b["start"])
        pad = "  " * depth
        f = lambda v: " ".join(f"{x:.6f}" for x in v)
        lines.append(f'{pad}<body name="{bid}" pos="{f(pos)}">')
        for t in joints.get(bid, []):
            lines.append(f'{pad}  <joint name="{t.get("id")}" type="hinge" axis="{f(axes[t.get("id")])}"/>')
        lines.append(f'{pad}  <geom type="capsule" size="0.03" fromto="0 0 0 {f(tip)}"/>')
        for c in order:
            if bones[c]["parent"] == bid:
                emit(c, depth + 1)
        lines.append(f"{pad}</body>")

    for bid in order:
        if bones[bid]["parent"] is None:
            emit(bid, 2)
    lines += ["  </worldbody>", "</mujoco>", ""]
    counts = {"bones": len(order), "dofs": len(tendons), "muscles": len(list(root.iter("muscle")))}
    return "\n".join(lines), counts


def build_harness(name="mj_kinematics"):
    """Builds bench/mujoco/NAME.cpp against the wheel's libmujoco into build/mujoco/NAME."""
    import mujoco
    pkg = os.path.dirname(mujoco.__file__)
    lib = [f for f in os.listdir(pkg) if f.startswith("libmujoco.so")][0]
    out = os.path.join(ROOT, "build", "mujoco", name)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    subprocess.run(["g++", "-O2", "-std=c++17", os.path.join(ROOT, "bench", "mujoco", name + ".cpp"),
                    "-I", os.path.join(pkg, "include"), os.path.join(pkg, lib),
                    f"-Wl,-rpath,{pkg}", "-o", out], check=True)
    return out


def sinew_figures(bench, models):
    env = dict(os.environ)
    if models:
        env["SINEW_BENCH_MODELS"] = models
    run = subprocess.run([bench, "--benchmark_filter=^BM_(Batch|One)/K[12]/human(/one)?(/pose:compact)?$",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True, env=env)
    data = json.loads(run.stdout)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            # "K1", "K2", "K1/one", "K2/pose:compact", ...: the name without BM_*/ and the model
            parts = b["run_name"].split("/")
            out["/".join([parts[1]] + parts[3:])] = b["ns_per_update"] * 1e9  # counters are in s
    return out, data["context"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--models")
    ap.add_argument("--bench", default=BENCH)
    ap.add_argument("--json")
    args = ap.parse_args()
    human = os.path.join(os.path.abspath(args.models) if args.models else os.path.join(ROOT, "models"), "human.xml")
    mjcf, counts = make_mjcf(human)
    os.makedirs(os.path.dirname(MJCF), exist_ok=True)
    with open(MJCF, "w") as f:
        f.write(mjcf)
    mj = json.loads(subprocess.run([build_harness(), MJCF], check=True, capture_output=True,
                                   text=True).stdout)
    sinew, context = sinew_figures(args.bench, os.path.abspath(args.models) if args.models else None)
    print(f"MuJoCo {mj['mujoco']} mj_kinematics, {mj['njnt']} hinges / {mj['nbody'] - 1} bodies "
          f"({os.path.relpath(MJCF, ROOT)}): {mj['median_ns']:.0f} ns a character (median of 9)")
    shape = f"{counts['bones']} bones, {counts['dofs']} degrees of freedom, {counts['muscles']} muscles"
    for k in sorted(sinew):
        per = f", {sinew[k] / counts['dofs']:.2f} ns a degree of freedom" if k.startswith("K2") else ""
        print(f"sinew {k} human ({shape}): {sinew[k]:.0f} ns a character{per} "
              f"(median of 5); MuJoCo / sinew = {mj['median_ns'] / sinew[k]:.1f}x")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"mujoco": mj, "sinew_ns_per_update": sinew, "human": counts,
                       "model": os.path.relpath(human, ROOT), "context": context}, f, indent=2)


if __name__ == "__main__":
    sys.exit(main())
