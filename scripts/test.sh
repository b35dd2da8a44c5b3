#!/usr/bin/env bash
# Every test: builds the project, then runs ctest (RTL lint and synthesis, rule cases on
# every engine, lock-step against the RTL, parsers, the codi program, formatting).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
ctest -j "$(nproc)" --output-on-failure
