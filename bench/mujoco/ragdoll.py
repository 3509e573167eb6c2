#!/usr/bin/env python3
"""MuJoCo's mj_step on sinew's human as a ragdoll, against sinew's ragdoll step, in one run.

The MJCF is written by build/release/bench/sinew_ragdoll_mjcf from models/human.xml: the same
capsules (radii, density, so masses), a ball joint where a joint has three degrees of freedom and
a hinge for each of a joint's one or two, with their limits and damping, a free root, the
ground, gravity and 1/240 s step; MuJoCo's own solver settings otherwise (its defaults).
Both fall limp from standing for a second: sinew's BM_RagdollStep/1 (both solvers), MuJoCo's
mj_step from C (bench/mujoco/mj_ragdoll.cpp). Called by run.sh.
  --json OUT     also write the figures as JSON
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare import build_harness  # noqa: E402  (the same builder, for mj_ragdoll.cpp)

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.path.join(ROOT, "build", "release", "bench")


def sinew_figures():
    run = subprocess.run([os.path.join(BUILD, "sinew_bench_physics"), "--benchmark_filter=^BM_RagdollStep/1/",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True)
    out = {}
    for b in json.loads(run.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            solver = "articulated" if b["run_name"].endswith("/1") else "xpbd"
            out[solver] = b["s_per_ragdoll_step"] * 1e9  # counters are in s
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json")
    args = ap.parse_args()
    mjcf = os.path.join(ROOT, "build", "mujoco", "human_ragdoll.xml")
    os.makedirs(os.path.dirname(mjcf), exist_ok=True)
    with open(mjcf, "w") as f:  # standing, its lowest capsule touching the ground (as the bench)
        subprocess.run([os.path.join(BUILD, "sinew_ragdoll_mjcf"), os.path.join(ROOT, "models", "human.xml"),
                        "0.03"], check=True, stdout=f)
    mj = json.loads(subprocess.run([build_harness("mj_ragdoll"), mjcf], check=True, capture_output=True,
                                   text=True).stdout)
    sinew = sinew_figures()
    print(f"MuJoCo {mj['mujoco']} mj_step, human ragdoll ({mj['ngeom'] - 1} capsules, {mj['njnt'] - 1} joints "
          f"and a free root), a second falling limp: {mj['median_ns'] / 1e3:.1f} us a step (median of 15; "
          f"root {mj['root_start_y']:.2f} m -> {mj['root_end_y']:.2f} m, up to {mj['most_contacts']} contacts)")
    for k in ("xpbd", "articulated"):
        if k in sinew:
            print(f"sinew {k} (BM_RagdollStep/1): {sinew[k] / 1e3:.1f} us a step (median of 5); "
                  f"MuJoCo / sinew = {mj['median_ns'] / sinew[k]:.2f}x")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"mujoco": mj, "sinew_ns_per_step": sinew}, f, indent=2)


if __name__ == "__main__":
    sys.exit(main())
