#!/usr/bin/env python3
"""Turns one machine's raw benchmark JSON into the markdown table of bench/results/ and docs/performance.md.

  python3 bench/results/report.py bench/results/NAME > bench/results/NAME.md

reads NAME-batch.json (sinew_bench_batch --benchmark_repetitions=N --benchmark_out=...) and
NAME-mujoco.json (bench/mujoco/run.sh --json ...). Figures are medians of the repetitions."""
import json
import sys


def medians(path):
    data = json.load(open(path))
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"]] = b
    return out, data["context"]


def main():
    name = sys.argv[1]
    b, ctx = medians(name + "-batch.json")
    mj = json.load(open(name + "-mujoco.json"))
    ns = lambda k: b[k]["ns_per_update"] * 1e9
    print(f"# Crowd update figures: {name.split('/')[-1]}\n")
    print(f"Host: {ctx.get('host_name', '?')}, {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, "
          f"run {ctx.get('date', '')}; sinew built by the release preset (RelWithDebInfo, batch.cpp at -O3).")
    print("Medians of the repetitions of one run of sinew_bench_batch; single-threaded cases are "
          "timed by CPU time, threads:all by wall-clock time. A joint is a bone.\n")
    print("| case | ISA | ns / character | ns / joint | joint updates / s | characters at 60 Hz a core |")
    print("|---|---|---:|---:|---:|---:|")
    for k, v in b.items():
        if not k.startswith(("BM_Batch/", "BM_One/")):
            continue
        print(f"| {k.split('/', 1)[1]} | {v.get('label', '')} | {ns(k):.0f} | {v['ns_per_joint'] * 1e9:.2f} | "
              f"{v['joint_updates_per_s'] / 1e6:.0f} M | {v['chars_60hz_per_core'] / 1e3:.0f} k |")
    print("\n| memory bound | bytes / character | copy ns / character | update ns / character | update / copy |")
    print("|---|---:|---:|---:|---:|")
    for model in ("human", "centipede"):
        for pose in ("", "/pose:compact"):
            for k in ("K2", "K3"):
                copy = f"BM_StreamCopy/{k}/{model}{pose}"
                run = f"BM_Batch/{k}/{model}{pose}"
                print(f"| {k} {model}{pose} | {b[run]['bytes_per_update']:.0f} | {ns(copy):.0f} | "
                      f"{ns(run):.0f} | {ns(run) / ns(copy):.2f} |")
    m = mj["mujoco"]
    s = mj["sinew_ns_per_update"]
    print(f"\nMuJoCo {m['mujoco']} mj_kinematics on the human's MJCF twin from compare.py ({m['njnt']} hinges, "
          f"{m['nbody'] - 1} bodies): {m['median_ns']:.0f} ns a character (median of 9 runs of 200,000 "
          f"calls, CPU time); sinew in the same run: " +
          ", ".join(f"{k} {v:.0f} ns ({m['median_ns'] / v:.1f}x faster)" for k, v in sorted(s.items())) + ".")
    print(f"""
Made with:

    cmake --preset release && cmake --build --preset release
    build/release/bench/sinew_bench_batch --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \\
        --benchmark_out={name}-batch.json --benchmark_out_format=json
    bash bench/mujoco/run.sh --json {name}-mujoco.json
    python3 bench/results/report.py {name} > {name}.md""")


if __name__ == "__main__":
    main()
