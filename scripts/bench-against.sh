#!/usr/bin/env bash
# Times the packed engine's growth in this tree against an earlier revision, on this machine
# in one sitting: bench/growth_ab.cc is built against each tree's own libraries (the earlier
# one's from `git archive REV`, in a temporary folder), and the two programs run one after the
# other ROUNDS times (default 3), each run with three repetitions in random order. Prints each
# benchmark's figures from every run, the median of each side and their ratio (this tree over
# REV). Usage: scripts/bench-against.sh REV [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ $# -lt 1 || $# -gt 2 || "$1" == -h || "$1" == --help ]]; then
  echo "usage: scripts/bench-against.sh REV [ROUNDS]" >&2
  exit 2
fi
rev=$1
rounds=${2:-3}
if ! [[ "$rounds" =~ ^[1-9][0-9]*$ ]]; then
  echo "scripts/bench-against.sh: ROUNDS must be a positive whole number, not '$rounds'" >&2
  exit 2
fi
if ! git rev-parse --verify --quiet "$rev^{commit}" >/dev/null; then
  echo "scripts/bench-against.sh: '$rev' is not a commit of this repository" >&2
  exit 2
fi
scripts/setup.sh >/dev/null
cmake --build build --target growth-ab codi_engines codi_format codi_common -j "$(nproc)" >/dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git archive "$rev" | tar -x -C "$work" --one-top-level=tree
for f in sim/engine.h sim/packed_engine.h format/random_genome.h; do
  if [[ ! -f "$work/tree/$f" ]]; then
    echo "scripts/bench-against.sh: $rev has no $f (the program needs its Engine interface)" >&2
    exit 1
  fi
done
cmake -S "$work/tree" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCODI_BUILD_TESTS=OFF \
  -DCODI_BUILD_BENCH=OFF >"$work/configure.log" 2>&1 ||
  { echo "scripts/bench-against.sh: configuring $rev failed ($work/configure.log):" >&2; tail -5 "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" --target codi_engines codi_format codi_common -j "$(nproc)" \
  >"$work/build.log" 2>&1 ||
  { echo "scripts/bench-against.sh: building $rev's libraries failed:" >&2; tail -5 "$work/build.log" >&2; exit 1; }
defs=()
grep -q GrowUntilStable "$work/tree/sim/engine.h" && defs=(-DCODI_HAVE_GROW_UNTIL_STABLE)
libs=("$work/build/sim/libcodi_engines.a" "$work/build/format/libcodi_format.a" "$work/build/common/libcodi_common.a")
c++ -O2 -std=c++17 "${defs[@]}" -I"$work/tree" bench/growth_ab.cc -o "$work/growth-ab-old" \
  "${libs[@]}" -lbenchmark -lpthread

run() {  # label binary: one run, its medians as "label,name,items_per_second" lines
  "$2" --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true \
    --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
    awk -F, -v l="$1" '$1 ~ /_median"$/ { n = $1; gsub(/"|_median|\/min_time:[0-9.]+/, "", n); print l "," n "," $7 }'
}
for ((r = 1; r <= rounds; ++r)); do
  echo "round $r of $rounds" >&2
  run old "$work/growth-ab-old" >>"$work/runs.csv"
  run new build/bench/growth-ab >>"$work/runs.csv"
done

echo "growth, 512 lanes, cell updates/s (G); this tree ($(git rev-parse --short HEAD)) against $rev"
cpu_field() { grep -m1 "^$1" /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'; }
echo "CPU: $(cpu_field 'model name') (family $(cpu_field 'cpu family'), model $(cpu_field 'model[[:space:]]')), $(nproc) CPUs, $rounds rounds"
python3 - "$work/runs.csv" <<'EOF'
import collections, statistics, sys
runs = collections.defaultdict(lambda: {"old": [], "new": []})
for line in open(sys.argv[1]):
    side, name, rate = line.strip().split(",")
    runs[name][side].append(float(rate) / 1e9)
print(f"{'benchmark (size/threads)':26} {'earlier':>22} {'this tree':>22} {'ratio':>6}")
for name in sorted(runs):
    old, new = runs[name]["old"], runs[name]["new"]
    fmt = lambda xs: " ".join(f"{x:.1f}" for x in xs)
    ratio = statistics.median(new) / statistics.median(old)
    print(f"{name:26} {fmt(old):>22} {fmt(new):>22} {ratio:5.2f}x")
EOF
