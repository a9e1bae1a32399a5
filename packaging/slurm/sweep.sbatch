#!/bin/bash
# A sweep as a Slurm job array: each task runs one shard of the same sweep, the task's id
# being the shard's number (smarm sweep --shard auto/SHARDS reads SLURM_ARRAY_TASK_ID), and
# writes OUT_DIR/shard-ID.csv; `smarm merge` then joins the shards into the CSV the whole
# sweep writes. README.md, "A 10,000-run study on a Slurm cluster".
#
#   sbatch --array=1-SHARDS sweep.sbatch SHARDS OUT_DIR SWEEP-ARGUMENTS...
#   smarm merge study.csv OUT_DIR/shard-*.csv
#
# SHARDS, the number of shards the sweep is split in, is declared here, not read from the
# array: a rerun of some of the tasks (sbatch --array=17, --array=3,9, or a stepped array
# such as --array=2-100:2) is an array of its own, and each of its tasks still runs shard ID
# of SHARDS. Every run's draws depend on the seed, the run's number and the key only, and a
# shard on its place in the split only: a rerun writes the same file.
#SBATCH --job-name=smarm-sweep
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --output=smarm-sweep-%A_%a.log
set -euo pipefail
usage="usage: sbatch --array=1-SHARDS sweep.sbatch SHARDS OUT_DIR SWEEP-ARGUMENTS..."
if [ $# -lt 3 ]; then
  echo "$usage" >&2
  exit 2
fi
if ! [[ $1 =~ ^[1-9][0-9]{0,6}$ ]]; then
  echo "sweep.sbatch: SHARDS '$1' is not a number of shards (1 to 1000000); $usage" >&2
  exit 2
fi
shards=$1
out=$2
shift 2
task=${SLURM_ARRAY_TASK_ID:?not in a Slurm job array (submit with sbatch --array=1-$shards)}
mkdir -p "$out"
smarm=${SMARM:-smarm}  # the smarm to run (default: the one on PATH)
exec "$smarm" sweep "$@" --shard "auto/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --csv "$out/shard-$task.csv"
