#!/usr/bin/env bash
# A training run on a Slurm cluster: one MPI rank per node, --jobs threads each; rank 0 runs the genetic algorithm
# and plays its share, every rank plays in-process matches. Submit from the repository's root (build/ on a shared
# file system), with the trainer's flags after the script:
#   sbatch scripts/slurm/trainer_mpi.sbatch --out runs/big --seed 1 --population 200
#   sbatch scripts/slurm/trainer_mpi.sbatch --resume runs/big        # after a rank died, a hang or the time limit
# Nodes, cores and the time limit: edit the #SBATCH lines or pass them to sbatch (sbatch --nodes 16 ...).
#SBATCH --job-name=keepaway-trainer
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=keepaway-trainer-%j.log
set -euo pipefail
if [ $# -eq 0 ]; then
  echo "usage: sbatch $0 --out RUN_DIR [trainer flags...] | --resume RUN_DIR" >&2
  exit 2
fi
# A resumed run keeps the evaluator its checkpoint names (mpi); a new one is told.
evaluator=(--evaluator mpi)
if [ "$1" = "--resume" ]; then evaluator=(); fi
# Open MPI from Debian starts under srun through PMIx; --jobs: the cores Slurm gave each task.
exec srun --mpi=pmix build/bin/trainer "${evaluator[@]}" --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
