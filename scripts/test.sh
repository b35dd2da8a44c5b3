#!/usr/bin/env bash
# Every test: builds the project, then runs ctest (RTL lint and synthesis, rule cases on
# every engine, lock-step against the RTL, parsers, the codi program, formatting), then the
# same C++ tests under AddressSanitizer + UndefinedBehaviorSanitizer, each parser's fuzz
# harness for a few seconds, and the packed engine's threaded tests under ThreadSanitizer
# (scripts/sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
(cd build && ctest -j "$(nproc)" --output-on-failure)
scripts/sanitize.sh
