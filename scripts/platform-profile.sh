#!/usr/bin/env bash
# The SystemC platform's figures (README, "SystemC virtual platform"). codi-sc runs the bundled
# controller for SAMPLES samples (default 2000) on the default world, three times writing
# steps.csv (the host reads every neuron each sample) and three times with --no-steps (only the
# two outputs, as a board's controller would); then once of each under callgrind, whose
# instruction counts are split by where they run: the verilated model and Verilator's runtime,
# SystemC's kernel (libsystemc: scheduler, events, signals, thread switches, TLM sockets), and
# the rest (the host program, the bus bridge, the robot, steps.csv, the C library).
# Writes out/platform/profile.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
samples="${1:-2000}"
scripts/setup.sh >/dev/null
command -v valgrind >/dev/null || { echo "platform-profile: needs valgrind (apt-get install valgrind)"; exit 1; }
out=out/platform
mkdir -p "$out"
cpu=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -1)
run=(build/platform/codi-sc --genome examples/controller-seed1.genome --max-samples "$samples"
     --out "$out/run")
split() {
  callgrind_annotate --inclusive=no --threshold=100 "$1" 2>/dev/null | awk '
    /^ *[0-9,]+ .*\[/ {
      n = $1; gsub(",", "", n)
      if ($0 ~ /libsystemc/) kernel += n
      else if ($0 ~ /Vcodi_sc|Verilated|verilated/) model += n
      else rest += n
      total += n
    }
    END {
      printf "  instructions %.3g: verilated model %.0f %%, SystemC kernel %.0f %%, the rest %.0f %%\n",
        total, 100 * model / total, 100 * kernel / total, 100 * rest / total
    }'
}
{
  echo "codi-sc, examples/controller-seed1.genome, default world, $samples samples; CPU: $cpu"
  for mode in steps no-steps; do
    extra=()
    [ "$mode" = no-steps ] && extra=(--no-steps)
    echo "$mode:"
    for i in 1 2 3; do "${run[@]}" "${extra[@]}" | tail -1 | sed 's/^/  /'; done
    valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.$mode" "${run[@]}" "${extra[@]}" \
      >/dev/null 2>&1
    split "$out/callgrind.$mode"
  done
} | tee "$out/profile.tmp"
mv "$out/profile.tmp" "$out/profile.txt"
echo "platform-profile: $out/profile.txt"
