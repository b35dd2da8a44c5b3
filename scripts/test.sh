#!/usr/bin/env bash
# Every test: builds the project, then runs ctest (RTL lint and synthesis, rule cases on
# every engine, lock-step against the RTL, parsers, the codi program, formatting), then the
# same C++ tests under AddressSanitizer + UndefinedBehaviorSanitizer, each parser's fuzz
# harness for a few seconds, and the packed engine's threaded tests under ThreadSanitizer
# (scripts/sanitize.sh). The checks labelled long (ctest -L long) are scripts/long-checks.sh's.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
(cd build && ctest -j "$(nproc)" --output-on-failure -LE long)
scripts/sanitize.sh
