#!/usr/bin/env bash
# The main job: builds the codi program (only), evolves a 5x5x5 CoDi-1Bit controller that drives the
# Khepera clockwise round the default world (default settings, packed engine), replays the
# best genome (trajectory, neuron counters, wheels, snapshots at samples 0 and 250, the
# report of its wall approaches) and analyzes it: its network with every neuron's role and
# the lesion of each neuron (the seed paper's Figs. 3-7).
# Extra arguments go to codi evolve (for example --seed 3).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh codi
run="out/evolve-$(date -u +%Y%m%d-%H%M%S)"
build/host/codi evolve --out "$run" "$@"
build/host/codi replay --genome "$run/best.genome" --params "$run/params.txt" --out "$run/replay" \
  --window 0:500 --snapshots 0,250
build/host/codi analyze --genome "$run/best.genome" --params "$run/params.txt" --robot --lesion \
  --out "$run/analysis"
echo "run-example: the run is in $run/ (log.csv, fitness.svg, best.genome);"
echo "  $run/replay/: trajectory.svg, activations.svg, wheels.svg, snapshot-0.svg,"
echo "  snapshot-250.svg, report.txt, steps.csv;"
echo "  $run/analysis/: network.svg, network.json, lesions.csv"
