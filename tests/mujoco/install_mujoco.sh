#!/usr/bin/env bash
# Installs MuJoCo from PyPI into a virtual environment (the build tree's), once, for the MuJoCo
# cross-check (tests/mujoco). Python's venv and pip come from scripts/install-deps.sh.
#   bash tests/mujoco/install_mujoco.sh build/release/mujoco-venv
set -euo pipefail
venv=${1:?usage: install_mujoco.sh VENV_DIR}
version=4.2.0
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import mujoco, sys; sys.exit(mujoco.__version__ != '$version')" 2>/dev/null; then
  exit 0
fi
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install --disable-pip-version-check -q "mujoco==$version"
"$venv/bin/python" -c "import mujoco; print('install_mujoco: MuJoCo', mujoco.__version__, 'in $venv')"
