#!/usr/bin/env bash
# The tests under sanitizers (part of scripts/test.sh):
#   build-asan: clang with AddressSanitizer + UndefinedBehaviorSanitizer and libFuzzer coverage;
#               runs the unit, lock-step, CLI and regression tests (all but the RTL lint and
#               synthesis runs and the format check; the gate-level runs, whose C++ is
#               icarus_test's, and signal_logic_test, vector logic without memory access, are
#               not built; loops over hundreds of random arenas take fewer, CODI_SANITIZED),
#               then each fuzz harness for CODI_FUZZ_SECONDS (default 5) seconds.
#   build-tsan: ThreadSanitizer; runs the packed engine's tests and the episode batches on its
#               threads: its worker pool, the growth passes two threads share and RunTasks
#               are the project's only threads.
# Both build one Verilator model, 5x5x5 (two words; the plain build has the others), and
# build-asan also its random power-up model.
# Usage: scripts/sanitize.sh [asan|tsan|all]   (after scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
jobs="$(nproc)"
sizes="5x5x5"
# Line tables are all the sanitizers' reports need (file and line of every frame).
common=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
        "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
        -DCODI_WERROR=ON -DCODI_BUILD_BENCH=OFF "-DCODI_VERILATOR_SIZES=$sizes"
        -DCODI_VERILATOR_XINIT_SIZES=5x5x5)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

if [ "$which" = all ] || [ "$which" = asan ]; then
  cmake -S . -B build-asan "${common[@]}" -DCODI_SANITIZE=address,undefined -DCODI_FUZZ=ON \
    -DCODI_FUZZ_SECONDS="${CODI_FUZZ_SECONDS:-5}" >/dev/null
  cmake --build build-asan -j "$jobs"
  (cd build-asan && ctest -j "$jobs" --output-on-failure -E '^(rtl\.|format\.)' -LE fuzz)
  (cd build-asan && ctest -j "$jobs" --output-on-failure -L fuzz)
fi
if [ "$which" = all ] || [ "$which" = tsan ]; then
  cmake -S . -B build-tsan "${common[@]}" -DCODI_SANITIZE=thread -DCODI_VERILATOR_XINIT_SIZES= \
    >/dev/null
  cmake --build build-tsan -j "$jobs" --target packed_test packed_threads_test episode_threads_test worker_pool_test
  (cd build-tsan && ctest -j "$jobs" --output-on-failure -R 'Packed|^EpisodeThreads\.|^WorkerPool\.')
fi
