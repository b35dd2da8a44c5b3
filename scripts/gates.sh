#!/usr/bin/env bash
# Gate-level lock-step at larger sizes: synthesizes the machine with Yosys (generic synth and
# synth_ice40), writes each netlist, compiles it into rtl/sim/codi_tb.v with Icarus Verilog,
# and runs gate_test's cases (random genomes, injects and clamps, both dendrite modes,
# thresholds 0, 2 and 6) against the reference engine at each SIZE (default 8x8x8). The test
# command does the same at 5x5x5 (about 45 s and 80 s of synthesis on a 2-core machine of this
# project's kind); at 8x8x8 the generic synthesis takes about 3.5 minutes.
# Usage: scripts/gates.sh [SIZE ...]   (after scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/tests/gate_test ] || scripts/setup.sh >/dev/null
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(8x8x8)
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
