#!/usr/bin/env bash
# The seed paper's two changes to the model, measured: input coding (range: a region per
# distance, spec section 8; binary: the paper's original model, one neuron per face injected
# only when far) x settle (1: no dummy signaling steps; 4: the default) over SEEDS seeds
# (default 10) each, every run with the defaults otherwise (population 100, up to 100
# generations, stopping at the first full lap). Prints per variant: seeds that reach a full
# lap, the median generations to the lap (of those that do), the median best fitness and the
# median wall time. Runs go to out/ablation/<coding>-settle<k>-seed<s>/; a run already there
# is resumed (so a killed ablation continues where it stopped).
# Usage: scripts/ablation.sh [SEEDS]   (after scripts/setup.sh)
# RANKS=N or MPIRUN=... runs each evolution over MPI ranks (scripts/mpi-launch.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/mpi-launch.sh
seeds="${1:-10}"
codi=build/host/codi
[ -x "$codi" ] || scripts/setup.sh codi >/dev/null
median() { sort -g | awk '{v[NR]=$1} END {if (NR==0) print "-"; else if (NR%2) print v[(NR+1)/2]; else print (v[NR/2]+v[NR/2+1])/2}'; }
printf '| coding | settle | seeds with a full lap | median generations to the lap | median best fitness | median wall time (s) |\n'
printf '|---|---|---|---|---|---|\n'
for coding in range binary; do
  for settle in 4 1; do
    laps=0; gens=(); bests=(); times=()
    for s in $(seq 1 "$seeds"); do
      dir="out/ablation/$coding-settle$settle-seed$s"
      if [ -f "$dir/params.txt" ]; then
        "${launch[@]}" "$codi" evolve --resume "$dir" >/dev/null 2>&1
      else
        "${launch[@]}" "$codi" evolve --seed "$s" --input-coding "$coding" --settle "$settle" --out "$dir" \
          >/dev/null 2>&1
      fi
      last=$(tail -n 1 "$dir/log.csv")
      best=$(echo "$last" | cut -d, -f5)
      bests+=("$best")
      times+=("$(echo "$last" | cut -d, -f6)")
      if [ "$best" = "1.000000" ]; then
        laps=$((laps + 1))
        gens+=("$(($(wc -l < "$dir/log.csv") - 1))")
      fi
    done
    printf '| %s | %s | %d of %d | %s | %s | %s |\n' "$coding" "$settle" "$laps" "$seeds" \
      "$(printf '%s\n' "${gens[@]:-}" | grep . | median)" \
      "$(printf '%s\n' "${bests[@]}" | median)" "$(printf '%s\n' "${times[@]}" | median)"
  done
done
