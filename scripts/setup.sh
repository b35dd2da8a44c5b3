#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing), configures the project
# in build/ and builds the targets named (default: all). Used by run-example.sh (which builds
# only codi) and test.sh.
# Usage: scripts/setup.sh [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(g++ cmake make verilator yosys libgtest-dev libbenchmark-dev libeigen3-dev clang-format
          clang libclang-rt-14-dev graphviz iverilog nextpnr-ice40 fpga-icestorm
          libsystemc-dev libfmt-dev nlohmann-json3-dev openmpi-bin libopenmpi-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCODI_WERROR=ON >/dev/null
if [ $# -eq 0 ]; then
  cmake --build build -j "$(nproc)"
else
  cmake --build build -j "$(nproc)" --target "$@"
fi
