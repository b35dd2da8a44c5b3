#!/usr/bin/env bash
# Evolves a general controller per seed and evaluates it on the held-out worlds, noise on.
#
# Training (codi evolve): the five bundled worlds (worlds/*.world) plus four random arenas (one
# of each shape, outer sides 700 to 1500 mm, corridors 180 to 280 mm), redrawn with new start
# poses and noise every 10 generations; 3 noisy trials per world (27 episodes per genome, 2700
# lanes per generation), fitness the mean over the worlds, episodes of at most 5000 samples
# that end after 500 samples without getting further round the loop, population 100.
# Validation: the bundled worlds and eight random arenas of their own, 3 noisy trials each,
# run by the elite every generation; the best genome is the best on them, and the run stops
# when one laps all 39 validation episodes, or after 220 generations.
# Held-out evaluation (codi evaluate): worlds/held-out/, which no evolution run reads, 5 noisy
# trials per world from evaluation seed 1000 (not the run's seed), full 30000-sample episodes
# without the stall end; then 64 trials per world, a closer estimate.
#
# Usage: scripts/general.sh [SEED ...]   (default 1 2 3 4 5; after scripts/setup.sh)
# Writes out/general/seed-S/ (the run; an interrupted run resumes), out/general/seed-S/held-out.txt
# and out/general/held-out.md, the table of every seed evaluated so far (atomically).
# GENERATIONS overrides the number of generations; RANKS=N or MPIRUN=... runs the evolutions
# and evaluations over MPI ranks (scripts/mpi-launch.sh), THREADS=N (default 2) engine threads
# per rank of a new run (a resumed run keeps its own), with the same results. ISLANDS=K (default 1) splits the population into K islands of
# 100/K genomes (--islands K --migrate-every 10 --migrants 2, the same evaluations a generation);
# OUT (default out/general) is where the runs go.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/mpi-launch.sh
codi=build/host/codi
[ -x "$codi" ] || scripts/setup.sh codi >/dev/null
seeds=("$@")
[ ${#seeds[@]} -eq 0 ] && seeds=(1 2 3 4 5)
generations=${GENERATIONS:-220}
out=${OUT:-out/general}
islands=${ISLANDS:-1}
mkdir -p "$out"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
for seed in "${seeds[@]}"; do
  dir=$out/seed-$seed
  start=$(date +%s.%N)
  if [ -f "$dir/params.txt" ]; then
    "${launch[@]}" "$codi" evolve --resume "$dir" --generations "$generations"
  else
    "${launch[@]}" "$codi" evolve --worlds worlds --random-worlds 4 --random-every 10 \
      --random-size-range 700:1500 --random-width-range 180:280 --validation-worlds 8 \
      --trials 3 --noise on --aggregate mean --max-samples 5000 --stall 500 --population $((100 / islands)) \
      --islands "$islands" --migrate-every 10 --migrants 2 \
      --generations "$generations" --seed "$seed" --threads "${THREADS:-2}" --out "$dir"
  fi
  end=$(date +%s.%N)
  "${launch[@]}" "$codi" evaluate --genome "$dir/best.genome" --params "$dir/params.txt" \
    --worlds worlds/held-out --trials 5 --noise on --max-samples 30000 --stall 0 --seed 1000 \
    >"$dir/held-out.txt.tmp"
  mv "$dir/held-out.txt.tmp" "$dir/held-out.txt"
  # The same with 64 trials per world: 5 trials are a small sample of the noise.
  "${launch[@]}" "$codi" evaluate --genome "$dir/best.genome" --params "$dir/params.txt" \
    --worlds worlds/held-out --trials 64 --noise on --max-samples 30000 --stall 0 --seed 1000 \
    >"$dir/held-out-64.txt.tmp"
  mv "$dir/held-out-64.txt.tmp" "$dir/held-out-64.txt"
  # The evolution's own clock (summed over resumed sessions), from the last log line.
  tail -1 "$dir/log.csv" | cut -d, -f6 >"$dir/seconds.txt"
  echo "seed $seed: $(tail -1 "$dir/held-out.txt") ($(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.0f", b - a }') s this session)"
done

# The table of every seed evaluated so far.
table=$out/held-out.md.tmp.$$
{
  echo "Held-out worlds, 5 noisy trials each (evaluation seed 1000), best controller of each"
  echo "seed (at most $generations generations; CPU: $cpu, 2 cores). Mean fitness per world; laps."
  echo
  header="| seed |"
  rule="|---:|"
  first=$(ls -d "$out"/seed-* | head -1)
  while read -r world _; do
    header+=" $(basename "$world" .world) |"
    rule+="---:|"
  done < <(grep -v '^all ' "$first/held-out.txt")
  echo "$header all | laps | 64 trials: all, worst world | evolution (s) |"
  echo "$rule---:|---:|---:|---:|"
  for d in $(ls -d "$out"/seed-* | sort -t- -k2 -n); do
    [ -f "$d/held-out.txt" ] || continue
    row="| ${d##*seed-} |"
    while read -r _ _ mean _ _ _ _; do row+=" $mean |"; done < <(grep -v '^all ' "$d/held-out.txt")
    read -r _ _ _ _ mean _ min _ laps < <(grep '^all ' "$d/held-out.txt")
    read -r _ _ _ _ mean64 _ < <(grep '^all ' "$d/held-out-64.txt")
    worst=$(grep -v '^all ' "$d/held-out-64.txt" | sort -k3 -n | head -1 |
      awk '{ n = split($1, p, "/"); sub(/\.world$/, "", p[n]); print $3 " " p[n] }')
    echo "$row $mean | $laps | $mean64, $worst | $(printf '%.0f' "$(cat "$d/seconds.txt")") |"
  done
} >"$table"
mv "$table" "$out/held-out.md"
cat "$out/held-out.md"
