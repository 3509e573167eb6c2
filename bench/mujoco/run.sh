#!/usr/bin/env bash
# MuJoCo's mj_kinematics on the human's tree (a hinge a degree of freedom, several in one body
# for a ball joint), beside sinew's K1/K2 in the same run, and MuJoCo's mj_step on the human as a ragdoll beside sinew's ragdoll step
# (ragdoll.py); prints both and their ratios. Installs MuJoCo from PyPI into build/mujoco-venv.
#   bash bench/mujoco/run.sh [--json OUT.json]   (the kinematics figures' JSON)
set -euo pipefail
cd "$(dirname "$0")/../.."
venv=build/mujoco-venv
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/python" -c "import mujoco" 2>/dev/null || "$venv/bin/pip" install -q mujoco
[ -x build/release/bench/sinew_bench_batch ] || { cmake --preset release >&2 && cmake --build --preset release >&2; }
"$venv/bin/python" bench/mujoco/compare.py "$@"
exec "$venv/bin/python" bench/mujoco/ragdoll.py
