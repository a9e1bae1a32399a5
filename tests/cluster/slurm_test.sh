#!/usr/bin/env bash
# packaging/slurm/sweep.sbatch on a real Slurm: starts munged (if not running), a one-node
# slurmctld and slurmd on private ports with a private slurm.conf, submits a 4-task job
# array with sbatch --wait, merges the shards with smarm merge and compares the result, byte
# for byte, with the same sweep run unsharded. Stops what it started.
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
conf=$work/slurm.conf
cat > "$conf" << CONF
ClusterName=smarmtest
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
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
SMARM=$smarm sbatch --wait --quiet --array=1-4 --chdir="$work" \
  "$src/packaging/slurm/sweep.sbatch" "$work/out" "${sweep_args[@]}" \
  || fail "the job array failed: $(cat "$work"/smarm-sweep-*.log 2>/dev/null | tail -5)"
shards=("$work"/out/shard-*.csv)
[ ${#shards[@]} -eq 4 ] || fail "expected 4 shards, found ${#shards[@]}"
"$smarm" merge "$work/merged.csv" "${shards[@]}"
"$smarm" sweep "${sweep_args[@]}" --csv "$work/whole.csv" 2> /dev/null > /dev/null
cmp "$work/merged.csv" "$work/whole.csv" || fail "the merged shards differ from the whole sweep"
rows=$(($(wc -l < "$work/merged.csv") - 1))
[ "$rows" -eq 10 ] || fail "the merged sweep has $rows rows, expected 10"
echo "slurm: 4 array tasks, merged $rows runs, identical to the unsharded sweep"
