#!/bin/bash
# A sweep as a Slurm job array: each task runs one shard of the same sweep (smarm sweep
# --shard auto reads SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT), writing OUT_DIR/
# shard-ID.csv; `smarm merge` then joins the shards into the CSV the whole sweep writes.
# README.md, "A 10,000-run study on a Slurm cluster".
#
#   sbatch --array=1-100 sweep.sbatch OUT_DIR SWEEP-ARGUMENTS...
#   smarm merge study.csv OUT_DIR/shard-*.csv
#
# The shard a task runs depends on its place in the array only, and every run's draws on
# the seed and the run's number only: a failed task is rerun alone
# (sbatch --array=17 sweep.sbatch …) and the merge is the same file.
#SBATCH --job-name=smarm-sweep
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --output=smarm-sweep-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch [--array=1-N] sweep.sbatch OUT_DIR SWEEP-ARGUMENTS..." >&2
  exit 2
fi
out=$1
shift
mkdir -p "$out"
smarm=${SMARM:-smarm}  # the smarm to run (default: the one on PATH)
exec "$smarm" sweep "$@" --shard auto --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --csv "$out/shard-${SLURM_ARRAY_TASK_ID:?not in a Slurm job array}.csv"
