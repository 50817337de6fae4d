#!/usr/bin/env bash
# A real Slurm run of a sweep (issue 12): starts a one-node Slurm from Debian's
# packages (munge, slurm-wlm) in a temporary folder, emits a 20-case sweep as a
# 20-task job array (`hybrid-studio sweep --emit slurm --chunk 1`), submits it with
# sbatch, waits for squeue to empty, merges, and checks that the merged table has 20
# rows, all "ok". It stops the daemons it started (by their pids), also on failure.
# Runs as root (munged and slurmd need it here); the setup is the one docs/studies.md
# describes for trying the array before a real cluster.
set -uo pipefail
exe=${1:?usage: run_slurm_sweep.sh HYBRID_STUDIO}
exe=$(readlink -f "$exe")
[[ $(id -u) -eq 0 ]] || { echo "FAIL: the one-node Slurm needs root (munged, slurmd)"; exit 1; }

tmp=$(mktemp -d /tmp/has_slurm_XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for log in "$tmp"/*.log; do [[ -f $log ]] && { echo "--- $log"; tail -n 20 "$log"; }; done
  exit 1
}
wait_for() {  # wait_for SECONDS COMMAND...: until the command succeeds
  local seconds=$1; shift
  for _ in $(seq $((seconds * 10))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.1; done
  return 1
}

# munge with a freshly made key; its own socket, so a system munged is left alone.
mkdir -p "$tmp"/munge "$tmp"/state "$tmp"/spool
mungekey --create --keyfile="$tmp/munge/munge.key" || fail "mungekey"
chmod 700 "$tmp/munge"
socket="$tmp/munge/munge.socket"
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --log-file="$tmp/munged.log" --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/seed" \
  >"$tmp/munged.out.log" 2>&1 &
pids+=($!)
wait_for 10 test -S "$socket" || fail "munged did not start"
munge --socket="$socket" -n | unmunge --socket="$socket" >/dev/null || fail "munge cannot encode and decode"

# slurm.conf naming this host; ports away from the defaults (a real Slurm may run).
host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=has-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
MaxArraySize=1001
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -f "$SLURM_CONF" -i >"$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
idle() { sinfo -h -N -o %t | grep -qx idle; }
wait_for 60 idle || fail "the node did not become idle: $(sinfo -N 2>&1)"

# 20 short plans: 5 values of the motor's weight, 4 of its gain.
cat >"$tmp/manifest.json" <<'JSON'
{
  "base": {"x0": [-0.7, 0.3, 0, 0, 0], "horizon_s": 0.2, "dt": 0.01},
  "axes": {"Wu[2]": {"log": {"from": 0.0001, "to": 0.01, "count": 5}},
           "ki": {"linear": {"from": 1.5, "to": 3, "count": 4}}},
  "plan": {"single_start": true, "budget_s": 60}
}
JSON
"$exe" sweep "$tmp/manifest.json" --out "$tmp/sweep" --emit slurm --chunk 1 >"$tmp/emit.log" 2>&1 || fail "sweep --emit slurm"
grep -q -- "--array=0-19" "$tmp/sweep/sweep.sbatch" || fail "the script is not a 20-task array: $(grep array "$tmp/sweep/sweep.sbatch")"
job=$(sbatch --parsable "$tmp/sweep/sweep.sbatch") || fail "sbatch"
echo "submitted array job $job"
queued() { [[ -n $(squeue -h -j "$job" 2>/dev/null) ]]; }
drained() { ! queued; }
wait_for 300 drained || fail "the array did not finish in 300 s: $(squeue -j "$job")"
tasks=$(ls "$tmp/sweep/logs"/slurm-"$job"_*.out 2>/dev/null | wc -l)
[[ $tasks -eq 20 ]] || fail "$tasks of 20 array tasks left an output file"

"$exe" merge "$tmp/sweep" >"$tmp/merge.log" 2>&1 || fail "merge: $(cat "$tmp/merge.log")"
rows=$(tail -n +2 "$tmp/sweep/merged.csv" | wc -l)
ok=$(tail -n +2 "$tmp/sweep/merged.csv" | grep -c ',ok,')
[[ $rows -eq 20 && $ok -eq 20 ]] || fail "merged table: $rows rows, $ok ok: $(cat "$tmp/sweep/merged.csv")"
grep -q "20 cases: 20 ok, 0 failed, 0 not run" "$tmp/merge.log" || fail "merge summary: $(cat "$tmp/merge.log")"
echo "ok: a 20-task Slurm array planned every case; merged.csv has 20 ok rows"
