#!/usr/bin/env bash
# Instructions and cache misses per cell update of every engine and packed kernel, counted by
# callgrind over a fixed number of steps (build/bench/step-counts, which codi-bench's set-up):
# the instructions exactly, the misses of a simulated first-level data cache and second-level
# cache with this machine's sizes (getconf; least recently used, no prefetching), so the figures
# repeat on any machine and need no hardware counters (codi-bench reads those where a machine
# exposes them). Valgrind runs no AVX-512, so the packed engine's figures are of its AVX2 and
# generic kernels, whose storage and order of steps are the AVX-512 kernels'.
# Writes out/counts.txt (atomically) and prints it.
# Usage: scripts/counts.sh [STEPS]   (signaling steps per case, default 16; growth: a quarter)
set -euo pipefail
cd "$(dirname "$0")/.."
steps="${1:-16}"
case "$steps" in
  '' | *[!0-9]*) echo "counts: STEPS '$steps': expected a number of steps, 1..1000" >&2; exit 2 ;;
esac
if [ "$steps" -lt 1 ] || [ "$steps" -gt 1000 ]; then
  echo "counts: STEPS $steps: expected 1..1000" >&2
  exit 2
fi
grow_steps=$(( steps / 4 > 0 ? steps / 4 : 1 ))
scripts/setup.sh >/dev/null
command -v valgrind >/dev/null || { echo "counts: needs valgrind (apt-get install valgrind)" >&2; exit 1; }
cmake --build build -j "$(nproc)" --target step-counts >/dev/null

conf() { getconf "$1" 2>/dev/null | grep -E '^[0-9]+$' || echo "$2"; }
d1="$(conf LEVEL1_DCACHE_SIZE 49152),$(conf LEVEL1_DCACHE_ASSOC 12),$(conf LEVEL1_DCACHE_LINESIZE 64)"
l2="$(conf LEVEL2_CACHE_SIZE 1048576),$(conf LEVEL2_CACHE_ASSOC 16),$(conf LEVEL2_CACHE_LINESIZE 64)"
cpu="$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -1) (family $(awk -F': ' \
  '/^cpu family/ { print $2; exit }' /proc/cpuinfo), model $(awk -F': ' \
  '/^model[[:space:]]*:/ { print $2; exit }' /proc/cpuinfo))"

mkdir -p out
tmp_dir=$(mktemp -d)
trap 'rm -rf "$tmp_dir"' EXIT
report="$tmp_dir/counts.txt"

# count LABEL ARGS...: one case; prints its line of the table.
count() {
  local label="$1"
  shift
  local file="$tmp_dir/callgrind.out"
  local updates
  updates=$(valgrind --tool=callgrind --instr-atstart=no --cache-sim=yes "--D1=$d1" "--LL=$l2" \
    --callgrind-out-file="$file" build/bench/step-counts "$@" 2>"$tmp_dir/valgrind.log" |
    awk '/cell updates/ { print $1 }') || {
    echo "counts: $label: step-counts failed under valgrind ($tmp_dir/valgrind.log):" >&2
    tail -5 "$tmp_dir/valgrind.log" >&2
    exit 1
  }
  awk -v label="$label" -v updates="$updates" '
    /^events:/ { for (i = 2; i <= NF; ++i) col[$i] = i - 1 }
    /^totals:/ {
      for (i = 2; i <= NF; ++i) v[i - 1] = $i
      ir = v[col["Ir"]]; d1 = v[col["D1mr"]] + v[col["D1mw"]]; l2 = v[col["DLmr"]] + v[col["DLmw"]]
      printf "%-44s %12.4g %12.4g %12.4g %12.4g\n", label, ir / updates, d1 / updates,
        l2 / updates, 512 * ir / updates
    }' "$file"
}

{
  echo "Per cell update, callgrind over $steps signaling steps ($grow_steps growth steps) a case"
  echo "CPU: $cpu; simulated caches: first-level data $d1, second level $l2 (size,ways,line)"
  echo "signaling: an active machine (every neuron injected, 256 steps); growth: a grown one"
  printf "%-44s %12s %12s %12s %12s\n" "case" "instructions" "L1D misses" "L2 misses" \
    "instr/512"
  for n in 5 24; do
    count "signal/reference/$n" engine=reference size=$n lanes=1 steps="$steps"
    count "signal/verilator/$n" engine=verilator size=$n lanes=1 steps="$steps"
    count "signal/packed-avx2/512/$n" size=$n lanes=512 isa=avx2 steps="$steps"
    count "signal/packed-generic/512/$n" size=$n lanes=512 isa=generic steps="$steps"
    count "signal/packed-avx2/64/$n" size=$n lanes=64 isa=avx2 steps="$steps"
  done
  for n in 5 24; do
    count "grow/reference/$n" engine=reference op=grow size=$n lanes=1 steps="$grow_steps"
    count "grow/packed-avx2/512/$n" op=grow size=$n lanes=512 isa=avx2 steps="$grow_steps"
  done
  echo "instr/512: instructions per 512 cell updates (a 512-bit vector of eight cells x 64 lanes)"
} >"$report"
mv "$report" out/counts.txt.tmp
mv out/counts.txt.tmp out/counts.txt
cat out/counts.txt
