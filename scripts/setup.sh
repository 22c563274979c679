#!/usr/bin/env bash
# Installs every build and run dependency of freefloat from Debian packages.
# Idempotent and non-interactive: safe to run again on a machine that has them.
set -euo pipefail

packages=(
  build-essential cmake ninja-build clang libclang-rt-dev   # clang-rt: the sanitizers
  libeigen3-dev            # spatial algebra on fixed-size types
  liburdfdom-dev           # URDF import (robots as the field writes them)
  libconsole-bridge-dev    # urdfdom's logger, which the loader silences
  libtinyxml2-dev          # line numbers and freefloat's URDF extensions
  nlohmann-json3-dev       # `--json` output
  libyaml-cpp-dev          # scenario files (YAML, as ros2_control configs are)
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev         # bench/
  libmujoco-dev            # the peer timed beside us in bench/
  gnuplot-nox              # the campaign's figures, from the data files it writes
  liblua5.4-dev            # Lua scripts and controllers in scenarios (src/script)
  libncurses-dev           # the station's operator console (a terminal UI)
  pybind11-dev python3-dev python3-numpy   # the Python module (python/)
  python3-pytest python3-matplotlib        # its tests, and docs/python.md's plotting example
  clang-format cppcheck
  clang-tidy-22            # skips system headers: 3x faster than Debian's default 14 here
  slurmctld slurmd slurm-client munge   # Slurm for the cluster round-trip test (scripts/slurm-local.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
echo "setup: all ${#packages[@]} packages present"
