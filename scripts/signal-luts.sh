#!/usr/bin/env bash
# Maps one cell's signaling step to 3-input LUTs with Yosys and ABC (bench/lut/abc.script:
# rounds of dc2, then dch, if -K 3 and mfs2), from the tree logic's record (bench/lut/
# signal_step.v) and from the mux logic's (signal_step_mux.v), and prints the LUT count for
# each threshold, dendrite mode and record: each 3-input LUT is one vpternlog, so the count is what a
# kernel generated from the rule would compute, to set against the hand-written kernels'
# operations (bench/README.md). Usage: scripts/signal-luts.sh [T...] (default: 2).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v yosys >/dev/null || { echo "signal-luts.sh: yosys is not installed" >&2; exit 1; }
thresholds=("$@")
[ ${#thresholds[@]} -gt 0 ] || thresholds=(2)
for t in "${thresholds[@]}"; do
  case "$t" in
    [0-6]) ;;
    *) echo "signal-luts.sh: threshold '$t': expected 0..6" >&2; exit 2 ;;
  esac
  for module in signal_step signal_step_mux; do
    for mode in xor or; do
      or=0
      [ "$mode" = or ] && or=1
      log=$(yosys -p "read_verilog bench/lut/$module.v; chparam -set T $t -set OR $or $module;
        synth -flatten -top $module; abc -lut 3 -script bench/lut/abc.script; opt_clean; stat" 2>&1) ||
        { echo "$log" | tail -5 >&2; exit 1; }
      luts=$(echo "$log" | awk '/\$lut/ {n = $2} END {print n + 0}')
      [ "$luts" -gt 0 ] || { echo "signal-luts.sh: no LUTs in Yosys's output" >&2; exit 1; }
      record=tree
      [ "$module" = signal_step_mux ] && record=mux
      echo "T=$t $mode, the $record logic's record: $luts LUTs"
    done
  done
done
