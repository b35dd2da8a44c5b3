#!/usr/bin/env bash
# The main job: builds the project, then grows and runs the bundled example genome on the
# cycle-accurate Verilator model of the RTL and on the reference engine, and checks that
# both give the same state dump.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
mkdir -p out
for engine in verilator reference; do
  build/host/codi run --genome examples/seed7-5x5x5.genome --engine "$engine" \
    --signal 200 --inject examples/seed7-5x5x5.inject --dump "out/example.$engine.state"
done
cmp out/example.verilator.state out/example.reference.state
echo "run-example: both engines agree; state dump in out/example.verilator.state"
