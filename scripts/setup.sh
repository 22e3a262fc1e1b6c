#!/usr/bin/env bash
# Installs the Debian packages the project needs (when run as root; otherwise
# prints the one apt-get line to run) and builds it in build/ (Release).
#   scripts/setup.sh                     install if needed, configure, build everything
#   scripts/setup.sh coupler fem_solver  the same, building only these targets
# It configures only when build/ has no CMake cache yet (the build itself
# reconfigures when a CMakeLists.txt changed), and prints one line saying
# what it builds and where the log is.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(build-essential cmake pkg-config libeigen3-dev libzmq3-dev cppzmq-dev libhdf5-dev hdf5-tools
          protobuf-compiler libprotobuf-dev libgtest-dev libomp-dev
          gmsh  # gmsh: tests/fem/gmsh_program_test.cpp meshes a .geo with it
          python3 python3-matplotlib  # python3, python3-matplotlib: scripts/awjm_sweep.py plots
          python3-zmq python3-protobuf)  # participants/*.py, the Python participants, and their system tests
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    echo "setup: installing ${missing[*]}" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq "${missing[@]}" >/dev/null
  else
    echo "setup: missing Debian packages. Run, as root:" >&2
    echo "  apt-get update && apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
fi

jobs=$(nproc 2>/dev/null || echo 2)
targets=()
for t in "$@"; do targets+=(--target "$t"); done
echo "setup: building ${*:-everything} in $root/build (log: $root/build.log)" >&2
: >"$root/build.log"
if [[ ! -f $root/build/CMakeCache.txt ]]; then
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >>"$root/build.log" 2>&1 ||
    { cat "$root/build.log" >&2; exit 1; }
fi
cmake --build "$root/build" -j"$jobs" "${targets[@]}" >>"$root/build.log" 2>&1 ||
  { grep -E "error|Error" "$root/build.log" | head -n 40 >&2; echo "setup: build failed, see build.log" >&2; exit 1; }
