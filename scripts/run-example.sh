#!/usr/bin/env bash
# The main job: builds the project, evolves a 5x5x5 CoDi-1Bit controller that drives the
# Khepera clockwise round the default world (default settings, packed engine), then replays
# the best genome and draws its trajectory, neuron counters and wheel speeds.
# Extra arguments go to codi evolve (for example --seed 3).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
run="out/evolve-$(date -u +%Y%m%d-%H%M%S)"
build/host/codi evolve --out "$run" "$@"
build/host/codi replay --genome "$run/best.genome" --params "$run/params.txt" --out "$run/replay"
echo "run-example: the run is in $run/ (log.csv, best.genome); pictures in $run/replay/:"
echo "  trajectory.svg (the path round the world), activations.svg, wheels.svg, steps.csv"
