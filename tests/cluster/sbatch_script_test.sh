#!/usr/bin/env bash
# packaging/slurm/sweep.sbatch without Slurm: the script run by bash with the environment
# Slurm gives an array's tasks, for the whole array and for the reruns the README describes
# (one task alone, a stepped array, a list). Each task must write shard ID of the declared
# count, whatever the array it is in; the shards merge into the unsharded sweep, byte for
# byte. (tests/cluster/slurm_test.sh runs the same on a real Slurm.)
#   sbatch_script_test.sh SMARM SOURCE_DIR
set -euo pipefail
smarm=$1
script=$2/packaging/slurm/sweep.sbatch
fail() { echo "FAILED: $*" >&2; exit 1; }

work=$(mktemp -d /tmp/smarm-sbatch.XXXXXX)
trap 'rm -rf "$work"' EXIT
sweep_args=(--preset step --set duration_s=1 --grid controller.K=5:10:2
            --sample controller.alpha=uniform:0.5:2 --samples 5 --seed 3)
"$smarm" sweep "${sweep_args[@]}" --csv "$work/whole.csv" > /dev/null 2>&1

# run_task SHARDS OUT ID COUNT MIN MAX [STEP]: the script as task ID of an array of COUNT
# tasks from MIN to MAX (the variables sbatch sets; no others from this environment).
run_task() {
  env -u SLURM_ARRAY_TASK_STEP SMARM="$smarm" SLURM_ARRAY_TASK_ID="$3" \
    SLURM_ARRAY_TASK_COUNT="$4" SLURM_ARRAY_TASK_MIN="$5" SLURM_ARRAY_TASK_MAX="$6" \
    ${7:+SLURM_ARRAY_TASK_STEP=$7} SLURM_CPUS_PER_TASK=1 \
    bash "$script" "$1" "$work/$2" "${sweep_args[@]}" > /dev/null 2> "$work/task.err"
}
task() {
  run_task "$@" || fail "task $3 of --array $5-$6${7:+:$7} (split in $1): $(cat "$work/task.err")"
}
merged() {
  "$smarm" merge "$work/$1.csv" "$work/$1"/shard-*.csv 2> "$work/merge.err" \
    || fail "$1: $(cat "$work/merge.err")"
  cmp "$work/$1.csv" "$work/whole.csv" || fail "$1: the merged shards differ from the whole sweep"
}

for id in 1 2 3 4; do task 4 array "$id" 4 1 4; done
merged array
# The README's rerun of a failed task: sbatch --array=3 is an array of one task, id 3.
cp "$work/array/shard-3.csv" "$work/first-shard-3.csv"
rm "$work/array/shard-3.csv"
task 4 array 3 1 3 3
cmp "$work/array/shard-3.csv" "$work/first-shard-3.csv" || fail "the rerun of task 3 differs"
merged array
# A split in 7 as a stepped array, --array=1-7:2 (ids 1 3 5 7), then --array=2-6:2.
for id in 1 3 5 7; do task 7 stepped "$id" 4 1 7 2; done
for id in 2 4 6; do task 7 stepped "$id" 3 2 6 2; done
merged stepped
# A split in 10: --array=3,9 (a list: ids 3 and 9, count 2), and the others.
for id in 3 9; do task 10 list "$id" 2 3 9; done
for id in 1 2 4 5 6 7 8 10; do task 10 list "$id" 10 1 10; done
merged list

# A task outside the declared split, and a count that is not one, are refused by name.
if run_task 4 bad 5 5 1 5; then fail "task 5 of a split in 4 ran"; fi
grep -q "SLURM_ARRAY_TASK_ID 5" "$work/task.err" || fail "task 5 of 4: $(cat "$work/task.err")"
if SLURM_ARRAY_TASK_ID=1 bash "$script" "$work/out" --preset step 2> "$work/usage.err"; then
  fail "the script ran without SHARDS"
fi
grep -q "is not a number of shards" "$work/usage.err" || fail "no SHARDS: $(cat "$work/usage.err")"
echo "sweep.sbatch: an array, a task rerun alone, a stepped array and a list each merge into the unsharded sweep"
