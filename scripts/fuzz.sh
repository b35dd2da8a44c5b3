#!/usr/bin/env bash
# Runs every fuzz harness (tests/fuzz/) for SECONDS each (default 600), one after the other,
# from the sanitizer build (built by scripts/sanitize.sh asan if missing), keeping the corpus in
# build-asan/tests/fuzz/corpus/<target>/. A crash, hang, leak or slow input is written to
# fuzz-findings/<target>/ and the script exits non-zero: reduce it (the harness with
# -minimize_crash=1), fix the cause, and add the input to tests/regressions/<target>/.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET ...]   (targets: genome state inject world params
# checkpoint sweep cli; default all)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(genome state inject world params checkpoint sweep cli)
if [ ! -x build-asan/tests/fuzz/fuzz_genome ]; then
  CODI_FUZZ_SECONDS=1 scripts/sanitize.sh asan >/dev/null
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${targets[@]}"; do
  corpus="build-asan/tests/fuzz/corpus/$t"
  findings="fuzz-findings/$t"
  mkdir -p "$corpus" "$findings"
  seeds=("tests/fuzz/seeds/$t")
  [ -d "tests/regressions/$t" ] && seeds+=("tests/regressions/$t")
  [ "$t" = world ] && seeds+=(worlds)
  echo "fuzz: $t for ${seconds}s"
  if ! "build-asan/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "${seeds[@]}" \
      2>"$findings/log.txt"; then
    echo "fuzz: $t found a problem: see $findings/"
    status=1
  fi
  grep -E '^stat::(number_of_executed_units|new_units_added)' "$findings/log.txt" | sed "s/^/  $t /"
  echo "  $t corpus: $(ls "$corpus" | wc -l) inputs"
done
exit $status
