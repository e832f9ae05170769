#!/usr/bin/env bash
# The same sweep on a real single-node Slurm cluster and locally must give the same
# results table (apart from wall times). Starts munged (unless one answers already),
# slurmctld and slurmd on this machine as root with a configuration of its own in a
# temporary folder, and stops what it started. Skips (exit 77) without root or Slurm.
#   tests/app/slurm_sweep_test.sh FOOTFALL_BINARY
set -euo pipefail
footfall=$1
sweep=tests/data/sweeps/crossing.yaml

for tool in munged munge slurmctld slurmd sbatch sinfo scontrol; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool is missing (scripts/install-deps --test installs slurm-wlm and munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: starting slurmctld and slurmd needs root"
  exit 77
fi

work=$(mktemp -d /tmp/footfall-slurm.XXXXXX)
started_munge=""
cleanup() {
  SLURM_CONF=$work/slurm.conf scontrol shutdown >/dev/null 2>&1 || true
  if [ -n "$started_munge" ]; then kill "$(cat "$work/munged.pid")" 2>/dev/null || true; fi
  sleep 1
  rm -rf "$work"
}
trap cleanup EXIT

if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  [ -f /etc/munge/munge.key ] || mungekey --create --keyfile=/etc/munge/munge.key
  munged --force --pid-file="$work/munged.pid"
  started_munge=yes
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
fi

host=$(hostname -s)
# Ports of our own, so that a cluster's daemons on this machine are not disturbed.
cat >"$work/slurm.conf" <<CONF
ClusterName=footfall-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = "idle" ] && break
  sleep 0.2
done
if [ "$(sinfo -h -o %T 2>/dev/null)" != "idle" ]; then
  echo "FAIL: the test cluster did not come up:"; tail -20 "$work"/slurm*.log; exit 1
fi

"$footfall" sweep "$sweep" --out "$work/local" -j "$(nproc)" >"$work/local.log" 2>&1 ||
  { echo "FAIL: the local sweep:"; tail -20 "$work/local.log"; exit 1; }
"$footfall" sweep "$sweep" --out "$work/slurm" --slurm --wait --runs-per-task 3 \
  --partition test --time 00:30:00 >"$work/slurm.log" 2>&1 ||
  { echo "FAIL: the Slurm sweep:"; tail -20 "$work/slurm.log"; tail -20 "$work"/slurm/logs/slurm-*.log 2>/dev/null; exit 1; }
grep -q "submitted Slurm job" "$work/slurm.log" || { echo "FAIL: nothing was submitted"; exit 1; }

# Every column but wall_s and realtime_factor (the last three are wall_s,
# realtime_factor, error).
strip() { awk -F, 'BEGIN { OFS = "," } { NF -= 3; print }' "$1"; }
if ! diff <(strip "$work/local/results.csv") <(strip "$work/slurm/results.csv"); then
  echo "FAIL: the Slurm sweep's results differ from the local sweep's"; exit 1
fi
rows=$(($(wc -l <"$work/slurm/results.csv") - 1))
done_rows=$(grep -c ",done," "$work/slurm/results.csv")
[ "$rows" -eq 81 ] && [ "$done_rows" -eq 81 ] ||
  { echo "FAIL: expected 81 done runs, got $done_rows of $rows"; exit 1; }
echo "PASS: 81 runs through Slurm ($(ls "$work"/slurm/logs/slurm-*.log | wc -l) array tasks) give the local results"
