#!/bin/bash
# A sweep over seeds as a Slurm job array (docs/cluster.md): array task N runs seed N of the
# experiment (every --set combination), in its own sweep folder OUT/seed-NNNN, one run at a time
# on all the task's cores. No MPI needed: the tasks are independent.
#
#   sbatch --array=1-30 tools/slurm/sweep-array.sbatch OUT EXPERIMENT.exp [--set KEY=V1,V2 ...] [-e MORE.exp ...]
#   bebal summarize OUT/seed-*/*/run_0001            # afterwards: mean ± sd per setting over the seeds
#
# A task that was killed or timed out continues where it stopped when it runs again (scontrol
# requeue, or sbatch the same array index again). Set BEBAL to the binary (default: bebal on
# PATH). The folders must be on a file system the nodes share.
#SBATCH --job-name=bebal-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=bebal-sweep-%A_%a.out
set -euo pipefail

if [[ $# -lt 2 || $1 == -h || $1 == --help ]]; then
  echo "usage: sbatch --array=1-30 $0 OUT EXPERIMENT.exp [--set KEY=V1,V2 ...] [-e MORE.exp ...]" >&2
  exit 2
fi
out=$1
experiment=$2
shift 2
seed=${SLURM_ARRAY_TASK_ID:?sweep-array.sbatch: submit me as a job array (sbatch --array=1-30 ...)}
[[ $seed =~ ^[0-9]+$ ]] || { echo "sweep-array.sbatch: SLURM_ARRAY_TASK_ID '$seed' is not a seed" >&2; exit 2; }
bebal=${BEBAL:-bebal}
cores=${SLURM_CPUS_PER_TASK:-1}
folder=$(printf '%s/seed-%04d' "$out" "$seed")
mkdir -p "$out"
echo "sweep-array.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$seed: seed $seed of $experiment into $folder, $cores thread(s)"
# Threads inside a run rather than one run per core: faster on the construction experiment
# (docs/experiments.md, "Options"). The task's cores, not the node's: Slurm may share the node.
# Run again: the sweep continues where it stopped.
exec "$bebal" sweep -e "$experiment" --seeds "$seed" "$@" --out "$folder" --jobs 1 --threads "$cores" --quiet
