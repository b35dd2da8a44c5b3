#!/usr/bin/env bash
# Runs codi-bench (every engine, growth and signaling, 5x5x5 and 24x24x24, packed at 64..512
# lanes on 1 and 2 threads) and keeps the results: Google Benchmark's JSON, with the machine in
# its context, and the console output with the summary of ratios, both under bench/results/.
# The repetitions of all benchmarks run in random order, so that a noisy spell of this shared
# machine spreads over them instead of falling on a few. Extra arguments go to codi-bench (for
# example --benchmark_filter=Signal).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p bench/results
stem="bench/results/$(date -u +%Y%m%d-%H%M%S)-$(hostname -s)"
build/bench/codi-bench --benchmark_color=false --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_enable_random_interleaving=true \
  --benchmark_out="$stem.json" --benchmark_out_format=json "$@" | tee "$stem.txt"
echo "results: $stem.json, $stem.txt"
