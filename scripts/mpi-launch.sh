# Sourced by the scripts whose codi commands spread over MPI ranks: sets launch, the words put
# before those commands. RANKS=N: mpirun -q -np N on this machine; MPIRUN: the launcher whole
# (MPIRUN=srun inside a Slurm job, MPIRUN="mpirun -q -np 64 --hostfile hosts" on a cluster).
# Neither: no launcher, one process.
launch=()
if [ -n "${MPIRUN:-}" ]; then
  read -r -a launch <<<"$MPIRUN"
elif [ "${RANKS:-1}" -gt 1 ]; then
  launch=(mpirun -q -np "$RANKS")
  # OpenMPI refuses to start as root without these.
  if [ "$(id -u)" -eq 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  fi
fi
