#!/usr/bin/env bash
# One-time (and idempotent) setup of the project: .venv/ with ROS 2 Jazzy from
# PyPI wheels and every pinned dependency, the wheels' CMake path fix, and a
# colcon build of ros2_ws/. Fast when nothing changed (hash stamps).
# Usage: bash scripts/setup.sh [--quiet]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
QUIET=0; [ "${1:-}" = "--quiet" ] && QUIET=1
say() { [ "$QUIET" = 1 ] || echo "[setup] $*"; }
VENV="$ROOT/.venv"
LOG="$ROOT/.venv-setup.log"

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else return 1; fi; }
apt_install() {
  command -v apt-get >/dev/null || return 1
  say "installing Debian packages: $*"
  as_root apt-get update -qq >>"$LOG" 2>&1 || true
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq "$@" >>"$LOG" 2>&1
}

# 1. An interpreter the wheels support (CPython 3.11-3.13).
pick_python() {
  for c in ${SD2_PYTHON:-} python3.13 python3.12 python3.11 python3; do
    command -v "$c" >/dev/null 2>&1 || continue
    if "$c" -c 'import sys; sys.exit(0 if (3, 11) <= sys.version_info[:2] <= (3, 13) else 1)' 2>/dev/null; then
      echo "$c"; return 0
    fi
  done
  return 1
}

if [ ! -x "$VENV/bin/python" ]; then
  PY=$(pick_python) || { echo "[setup] error: need CPython 3.11, 3.12 or 3.13 on PATH (or SD2_PYTHON=...)" >&2; exit 1; }
  say "creating .venv with $($PY --version 2>&1)"
  if ! "$PY" -m venv "$VENV" >>"$LOG" 2>&1; then
    rm -rf "$VENV"
    v=$("$PY" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')
    apt_install "python$v-venv" || apt_install python3-venv || { echo "[setup] error: python -m venv failed; install python3-venv" >&2; exit 1; }
    "$PY" -m venv "$VENV"
  fi
fi
VPY="$VENV/bin/python"
PYVER=$("$VPY" -c 'import sys; print(f"{sys.version_info[0]}.{sys.version_info[1]}")')

# 2. Pinned Python dependencies (re-run only when requirements.txt changed).
REQ_HASH=$(sha256sum requirements.txt | cut -d' ' -f1)
# One stamp per requirements content: checkouts (git worktrees) that share one
# .venv do not reinstall each time another one has run.
REQ_STAMP="$VENV/.sd2-req-$REQ_HASH"
if [ ! -f "$REQ_STAMP" ]; then
  say "installing pinned dependencies (requirements.txt) ..."
  # The wheels' bootstrapper re-executes python with LD_LIBRARY_PATH; harmless here.
  "$VPY" -m pip install -q --disable-pip-version-check -r requirements.txt >>"$LOG" 2>&1 \
    || { tail -20 "$LOG" >&2; echo "[setup] error: pip install failed (log: $LOG)" >&2; exit 1; }
  touch "$REQ_STAMP"
  rm -f "$VENV/.sd2-cmake-fixed"
fi

# 3. The wheels' packaging defect: exported CMake targets of every message
#    package's Python bindings hard-code the wheel builder's /opt/python/...
#    include paths; point them at this interpreter and this numpy (venv only).
if [ ! -f "$VENV/.sd2-cmake-fixed" ]; then
  PYINC=$("$VPY" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
  NPINC=$("$VPY" -c 'import numpy; print(numpy.get_include())')
  n=0
  while IFS= read -r -d '' f; do
    sed -i -E \
      -e "s#/opt/python/cp[0-9]+-cp[0-9]+/lib/python[0-9.]+/site-packages/numpy/_core/include#${NPINC}#g" \
      -e "s#/opt/python/cp[0-9]+-cp[0-9]+/include/python[0-9.]+#${PYINC}#g" "$f"
    n=$((n + 1))
  done < <(grep -lZ "/opt/python/" "$VENV"/share/*/cmake/*.cmake 2>/dev/null || true)
  say "fixed wheel CMake include paths in $n files"
  touch "$VENV/.sd2-cmake-fixed"
fi

# 4. System build tools for the interface package.
missing=()
command -v cmake >/dev/null || missing+=(cmake)
command -v g++ >/dev/null || missing+=(g++)
command -v make >/dev/null || missing+=(make)
if [ ${#missing[@]} -gt 0 ]; then
  apt_install "${missing[@]}" || { echo "[setup] error: need ${missing[*]} (apt-get install ${missing[*]})" >&2; exit 1; }
fi

# 5. colcon build of the workspace (re-run only when ros2_ws/src changed).
SRC_HASH=$( { find ros2_ws/src -type f ! -path '*/__pycache__/*' ! -name '*.pyc' -print0 | sort -z | xargs -0 sha256sum; echo "$REQ_HASH"; } | sha256sum | cut -d' ' -f1)
if [ "$(cat ros2_ws/.sd2-src-hash 2>/dev/null)" != "$SRC_HASH" ] || [ ! -f ros2_ws/install/setup.bash ]; then
  say "colcon build of ros2_ws ..."
  (
    export PATH="$VENV/bin:$PATH" VIRTUAL_ENV="$VENV"
    export AMENT_PREFIX_PATH="$VENV" CMAKE_PREFIX_PATH="$VENV"
    LIBS="$VENV/lib"; for d in "$VENV"/lib/python"$PYVER"/site-packages/ros_*.libs; do [ -d "$d" ] && LIBS="$LIBS:$d"; done
    export LD_LIBRARY_PATH="$LIBS${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" _ROS_WHEELS_BOOTSTRAP_COMPLETE=1
    export PYTHONWARNINGS="ignore::DeprecationWarning,ignore::UserWarning"
    cd ros2_ws
    # --symlink-install links every data file; a file removed from src leaves a dangling link in build/ and
    # install/ that setuptools then fails to copy ("doesn't exist or not a regular file"): drop those links
    find build install -xtype l -delete 2>/dev/null || true
    colcon --log-base log build --symlink-install --event-handlers console_cohesion- \
      --cmake-args -DPython3_EXECUTABLE="$VPY" -DBUILD_TESTING=OFF >>"$LOG" 2>&1
  ) || { tail -40 "$LOG" >&2; echo "[setup] error: colcon build failed (log: $LOG)" >&2; exit 1; }
  echo "$SRC_HASH" > ros2_ws/.sd2-src-hash
fi
say "ready: source scripts/env.sh"
