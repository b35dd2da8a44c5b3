#!/usr/bin/env bash
# The checks too long for the test command (scripts/test.sh): the ctest tests labelled long
# (the RTL lint at 64x64x64, the largest size allowed: about a minute of Verilator) and the
# gate-level lock-step at 8x8x8 of scripts/gates.sh (both flows, all twelve cases).
# Usage: scripts/long-checks.sh   (installs what is missing and builds, as scripts/test.sh does)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
(cd build && ctest -j "$(nproc)" --output-on-failure -L long)
scripts/gates.sh 8x8x8
