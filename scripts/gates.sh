#!/usr/bin/env bash
# Gate-level lock-step at other sizes: synthesizes the machine as one-word tiles with Yosys
# (generic synth and synth_ice40, kept hierarchical), writes each netlist, compiles it into
# rtl/sim/codi_tb.v with Icarus Verilog, and runs gate_test's cases (random genomes, injects
# and clamps, both dendrite modes, thresholds 0, 2 and 6) against the reference engine at each
# SIZE (default 8x8x8). The test command runs every case at 5x5x5 (one tile, flat netlists).
# Usage: scripts/gates.sh [SIZE ...]   (after scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/tests/gate_test ] || scripts/setup.sh >/dev/null
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(8x8x8)
for size in "${sizes[@]}"; do
  [[ "$size" =~ ^([1-9][0-9]?)x([1-9][0-9]?)x([1-9][0-9]?)$ ]] &&
    ((BASH_REMATCH[1] <= 64 && BASH_REMATCH[2] <= 64 && BASH_REMATCH[3] <= 64)) ||
    { echo "gates.sh: size '$size' is not XxYxZ (each 1..64)" >&2; exit 2; }
done
dir=build/tests/gates
mkdir -p "$dir"
for size in "${sizes[@]}"; do
  IFS=x read -r x y z <<<"$size"
  for flow in synth synth_ice40; do
    echo "gates: $flow $size"
    time cmake -DYOSYS="$(command -v yosys)" -DIVERILOG="$(command -v iverilog)" \
      -DRTL_DIR="$PWD/rtl" -DFLOW="$flow" -DX="$x" -DY="$y" -DZ="$z" \
      -DOUT="$PWD/$dir/${flow}_${size}.vvp" -P rtl/gate_netlist.cmake
  done
  CODI_GATE_SIZE="$size" build/tests/gate_test
done
