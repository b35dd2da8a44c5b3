#!/usr/bin/env bash
# A Slurm batch job: a study of the general-controller recipe (scripts/general.sh) over many
# seeds on a cluster. Each seed is one job step on one node (its evolution and held-out
# evaluations over that node's ranks); Slurm runs as many steps at once as the allocation has
# nodes and queues the rest. Submit from the project's folder, after scripts/setup.sh:
#   sbatch --nodes=64 examples/general-study.sbatch 1 100
# Results: out/general/seed-S/ per seed and out/general/held-out.md; a job cut off by its time
# limit resumes every unfinished seed when submitted again.
#SBATCH --job-name=codi-general
#SBATCH --ntasks-per-node=2
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=codi-general-%j.log
set -euo pipefail
first=${1:-1}
last=${2:-100}
mkdir -p out/general
for seed in $(seq "$first" "$last"); do
  # One node's two ranks per seed; --exact keeps the steps from sharing cores.
  MPIRUN="srun --nodes=1 --ntasks=2 --cpus-per-task=1 --exact" THREADS=1 \
    scripts/general.sh "$seed" >"out/general/seed-$seed.log" 2>&1 &
done
wait
