#!/usr/bin/env python3
"""MuJoCo's mj_kinematics against sinew's batch update, in one run (called by run.sh).

The MuJoCo model, human20.xml, is sinew's human as an MJCF tree: 25 bodies at the bones' rest
positions, a hinge joint where sinew has a tendon (20), none where the joint is rigid (5).
  --regenerate   write bench/mujoco/human20.xml again from models/human.xml
  --json OUT     also write the figures as JSON
"""
import argparse
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MJCF = os.path.join(ROOT, "bench", "mujoco", "human20.xml")
BENCH = os.path.join(ROOT, "build", "release", "bench", "sinew_bench_batch")


def vec(s):
    return [float(x) for x in s.split()]


def make_mjcf(human_xml):
    root = ET.parse(human_xml).getroot()
    bones = {}
    order = []
    for b in root.iter("bone"):
        parent = b.get("parent")
        start = vec(b.get("start")) if b.get("start") else bones[parent]["end"]
        bones[b.get("id")] = {"parent": parent, "start": start, "end": vec(b.get("end"))}
        order.append(b.get("id"))
    hinge = {t.get("end"): t for t in root.iter("tendon")}
    lines = ['<mujoco model="human20">',
             '  <!-- Written by bench/mujoco/compare.py --regenerate from models/human.xml. -->',
             '  <worldbody>']

    def emit(bid, depth):
        b = bones[bid]
        origin = bones[b["parent"]]["start"] if b["parent"] else [0.0, 0.0, 0.0]
        pos = [b["start"][i] - origin[i] for i in range(3)]
        tip = [b["end"][i] - b["start"][i] for i in range(3)]
        pad = "  " * depth
        f = lambda v: " ".join(f"{x:.4f}" for x in v)
        lines.append(f'{pad}<body name="{bid}" pos="{f(pos)}">')
        if bid in hinge:
            axis = hinge[bid].get("axis") or "1 0 0"
            lines.append(f'{pad}  <joint name="{hinge[bid].get("id")}" type="hinge" axis="{axis}"/>')
        lines.append(f'{pad}  <geom type="capsule" size="0.03" fromto="0 0 0 {f(tip)}"/>')
        for c in order:
            if bones[c]["parent"] == bid:
                emit(c, depth + 1)
        lines.append(f"{pad}</body>")

    for bid in order:
        if bones[bid]["parent"] is None:
            emit(bid, 2)
    lines += ["  </worldbody>", "</mujoco>", ""]
    return "\n".join(lines)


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


def sinew_figures():
    run = subprocess.run([BENCH, "--benchmark_filter=^BM_(Batch|One)/K[12]/human(/one)?(/pose:compact)?$",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True)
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
    ap.add_argument("--regenerate", action="store_true")
    ap.add_argument("--json")
    args = ap.parse_args()
    if args.regenerate:
        with open(MJCF, "w") as f:
            f.write(make_mjcf(os.path.join(ROOT, "models", "human.xml")))
    mj = json.loads(subprocess.run([build_harness(), MJCF], check=True, capture_output=True,
                                   text=True).stdout)
    sinew, context = sinew_figures()
    print(f"MuJoCo {mj['mujoco']} mj_kinematics, {mj['njnt']} hinges / {mj['nbody'] - 1} bodies: "
          f"{mj['median_ns']:.0f} ns a character (median of 9)")
    for k in sorted(sinew):
        print(f"sinew {k} human (25 bones, 20 hinges, 40 muscles): {sinew[k]:.0f} ns a character "
              f"(median of 5); MuJoCo / sinew = {mj['median_ns'] / sinew[k]:.1f}x")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"mujoco": mj, "sinew_ns_per_update": sinew, "context": context}, f, indent=2)


if __name__ == "__main__":
    sys.exit(main())
