#!/usr/bin/env bash
# packaging/slurm/sweep.sbatch on a real Slurm: starts munged (if not running), a one-node
# slurmctld and slurmd on private ports with a private slurm.conf, and checks, byte for byte
# against the same sweep run unsharded, the shards merged with smarm merge after: a 4-task
# job array (sbatch --wait); the README's rerun of one failed task alone (--array=3); a split
# in 5 run as a stepped array (--array=1-5:2) and a list of the rest (--array=2,4). Stops
# what it started.
#   slurm_test.sh SMARM SOURCE_DIR
# Exit 77 (skipped, with the reason) only where Slurm cannot start here.
set -euo pipefail
smarm=$1
src=$2
skip() { echo "SKIPPED: $*" >&2; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }

for tool in slurmctld slurmd sbatch sinfo munged; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (bash packaging/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "starting munged and the Slurm daemons needs root"

work=$(mktemp -d /tmp/smarm-slurm.XXXXXX)
chmod 755 "$work"
started_munge=""
cleanup() {
  for pid_file in "$work/slurmd.pid" "$work/slurmctld.pid"; do
    [ -f "$pid_file" ] && kill "$(cat "$pid_file")" 2> /dev/null || true
  done
  if [ -n "$started_munge" ] && [ -f /run/munge/munged.pid ]; then
    kill "$(cat /run/munge/munged.pid)" 2> /dev/null || true
  fi
  sleep 1
  rm -rf "$work"
}
trap cleanup EXIT

# munge, the authentication Slurm uses: as the munge user, its key from the package.
if ! pgrep -x munged > /dev/null; then
  mkdir -p /run/munge && chown munge:munge /run/munge && chmod 755 /run/munge
  runuser -u munge -- munged || skip "munged does not start"
  started_munge=yes
fi

host=$(hostname -s)
cpus=$(nproc)
# Two free ports, not fixed ones: another build's test may run a Slurm of its own at once.
listening=$(ss -Htln 2> /dev/null | awk '{print $4}' | sed 's/.*://' || true)
free_port() {
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 20000))
    grep -qx "$p" <<< "$listening" || { echo "$p"; return; }
  done
  skip "no free port found"
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ -n "$ctld_port" ] && [ -n "$slurmd_port" ] || skip "no free port found"
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
conf=$work/slurm.conf
cat > "$conf" << CONF
ClusterName=smarmtest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=smarm Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$conf
slurmctld -f "$conf" || skip "slurmctld does not start: $(tail -3 "$work/slurmctld.log" 2>/dev/null)"
slurmd -f "$conf" || skip "slurmd does not start: $(tail -3 "$work/slurmd.log" 2>/dev/null)"
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2> /dev/null | head -1 || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || skip "the node is not idle after 30 s (state '$state'): $(tail -3 "$work/slurmctld.log")"

sweep_args=(--preset step --set duration_s=5 --grid controller.K=5:10:2
            --sample controller.alpha=uniform:0.5:2 --sample plant.h0_W_per_m2K=normal:10%
            --samples 5 --seed 3 --metrics-from 1)
"$smarm" sweep "${sweep_args[@]}" --csv "$work/whole.csv" 2> /dev/null > /dev/null
rows=$(($(wc -l < "$work/whole.csv") - 1))
[ "$rows" -eq 10 ] || fail "the whole sweep has $rows rows, expected 10"

# submit SHARDS OUT ARRAY: the sweep's tasks ARRAY of a split in SHARDS, waited for.
submit() {
  SMARM=$smarm sbatch --wait --quiet --array="$3" --chdir="$work" \
    "$src/packaging/slurm/sweep.sbatch" "$1" "$work/$2" "${sweep_args[@]}" \
    || fail "the job array $3 failed: $(cat "$work"/smarm-sweep-*.log 2> /dev/null | tail -5)"
}
# merged OUT N: the shards in OUT, N of them, merge into the whole sweep's CSV.
merged() {
  local shards=("$work/$1"/shard-*.csv)
  [ ${#shards[@]} -eq "$2" ] || fail "$1: expected $2 shards, found ${#shards[@]}"
  "$smarm" merge "$work/$1.csv" "${shards[@]}" || fail "$1: the shards do not merge"
  cmp "$work/$1.csv" "$work/whole.csv" || fail "$1: the merged shards differ from the whole sweep"
}

submit 4 out 1-4
merged out 4
# A failed task rerun alone, as the README says: an array of one task (id 3, count 1,
# min 3) still runs shard 3 of 4.
rm "$work/out/shard-3.csv"
submit 4 out 3
grep -qx "# smarm sweep shard 3/4: runs \[5, 7) of 10" <(head -1 "$work/out/shard-3.csv") \
  || fail "the rerun of task 3 is not shard 3/4: $(head -1 "$work/out/shard-3.csv")"
merged out 4
# A stepped array (ids 1, 3, 5; step 2) and a list (2, 4): each task its own shard of 5.
submit 5 stepped 1-5:2
submit 5 stepped 2,4
merged stepped 5
echo "slurm: a 4-task array, its task 3 rerun alone, a stepped array and a list of a split in 5: each merged into the $rows runs of the unsharded sweep, byte for byte"
