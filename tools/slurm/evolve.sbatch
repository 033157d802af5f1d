#!/bin/bash
# One evolution on a Slurm cluster with Open MPI (docs/cluster.md): rank 0 runs the GA and
# writes the logs, every other rank evaluates individuals on its --cpus-per-task threads.
#
#   sbatch tools/slurm/evolve.sbatch EXPERIMENT.exp [bebal evolve options: --seed N --generations N]
#   sbatch tools/slurm/evolve.sbatch --resume RUN_DIR          # continue a stopped or killed run
#
# Needs bebal built with MPI (cmake --preset mpi) on a file system every node sees: each rank
# reads the experiment's files itself, rank 0 writes LOG_FOLDER/run_NNNN. Set BEBAL to the
# binary (default: bebal on PATH) and BEBAL_LAUNCHER=srun to start the ranks with srun
# (Slurm's PMIx) instead of Open MPI's mpirun. Change the #SBATCH lines (or override them on
# the sbatch command line) for your job: ntasks = 1 master + the worker ranks.
#SBATCH --job-name=bebal-evolve
#SBATCH --ntasks=5
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=bebal-evolve-%j.out
set -euo pipefail

if [[ $# -lt 1 || $1 == -h || $1 == --help ]]; then
  echo "usage: sbatch $0 EXPERIMENT.exp [bebal evolve options] | sbatch $0 --resume RUN_DIR" >&2
  exit 2
fi
if [[ $1 == --resume ]]; then
  [[ $# -ge 2 ]] || { echo "evolve.sbatch: --resume needs the run folder" >&2; exit 2; }
  what=(--resume "$2")
  shift 2
else
  what=(-e "$1")
  shift
fi
bebal=${BEBAL:-bebal}
ntasks=${SLURM_NTASKS:?evolve.sbatch: run me with sbatch (SLURM_NTASKS is not set)}
threads=${SLURM_CPUS_PER_TASK:-1}
command=("$bebal" evolve "${what[@]}" --threads "$threads" "$@")
echo "evolve.sbatch: job ${SLURM_JOB_ID:-?}: $ntasks rank(s) (1 master + $((ntasks - 1)) worker(s)) x $threads thread(s) on ${SLURM_JOB_NODELIST:-?}"
if [[ ${BEBAL_LAUNCHER:-mpirun} == srun ]]; then
  # Since Slurm 22.05 srun does not inherit --cpus-per-task from the job: pass it on.
  exec srun --mpi=pmix --ntasks="$ntasks" --cpus-per-task="$threads" "${command[@]}"
fi
# Open MPI's mpirun reads the Slurm allocation itself; --bind-to none leaves each rank's
# threads free to use the cores Slurm gave its task (the default binds a rank to one core).
exec mpirun -np "$ntasks" --bind-to none "${command[@]}"
