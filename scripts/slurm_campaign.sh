#!/usr/bin/env bash
# A Monte Carlo campaign on a Slurm cluster: one MPI rank per task, threads per
# rank from --cpus-per-task. Submit from the repository folder after building:
#   sbatch scripts/slurm_campaign.sh [SCENARIO] [RUNS] [SEED]
# Slurm sends SIGTERM 120 s before the time limit (--signal); every rank finishes the chunk
# in flight, rank 0 commits it, and the same sbatch line (or a requeue after preemption or
# a node failure) continues with --resume from DIR/chunks. The final runs.csv and
# summary.json are the same bytes as a single-process run. OUT=DIR sets the folder.
#SBATCH --job-name=unthrottled-mc
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --signal=TERM@120
#SBATCH --requeue
#SBATCH --output=unthrottled-mc-%j.log
set -euo pipefail
scenario=${1:-scenarios/paper_landing_dispersed.yaml}
runs=${2:-1000000}
seed=${3:-1}
out=${OUT:-out/$(basename "$scenario" .yaml)/montecarlo-$runs-$seed}
mkdir -p "$out"
# srun starts the ranks (PMIx; `srun --mpi=list` shows what the cluster offers). Without
# srun's MPI support: mpirun -n "$SLURM_NTASKS" --map-by ppr:"$SLURM_NTASKS_PER_NODE":node:pe="$SLURM_CPUS_PER_TASK" ...
srun --mpi=pmix --cpu-bind=cores build/unthrottled montecarlo "$scenario" --runs "$runs" --seed "$seed" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --resume "$out" --progress
