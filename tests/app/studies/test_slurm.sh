#!/usr/bin/env bash
# A planned study under a real single-node Slurm: the test installs slurm-wlm and munge if they
# are missing (tools/setup-slurm.sh), writes a minimal slurm.conf in a temporary folder, starts
# munged, slurmctld and slurmd on localhost (its own ports and sockets, as root, no init system
# needed), submits the plan's slurm-array.sh with `sbatch --wait`, stops the daemons, collects,
# and checks that the coarse 2D wall-viscosity study gives the same wall_viscosity.csv and run
# checksums as when run directly, and that resubmitting the finished array runs nothing.
# Exits 77 (ctest: skipped) only when the packages cannot be installed (no apt source).
# usage: test_slurm.sh SPHDROP_BINARY REPO_ROOT
set -euo pipefail
sphdrop=$1
root=$2
tmp=$(mktemp -d)
fail() { echo "FAIL: $*" >&2; for f in "$tmp"/log/*.log; do echo "== $f" >&2; tail -n 20 "$f" >&2; done; exit 1; }
"$root/tools/setup-slurm.sh" > /dev/null || { echo "SKIP: slurm-wlm and munge could not be installed"; exit 77; }

mkdir -p "$tmp/state" "$tmp/spool" "$tmp/log"
export SLURM_CONF=$tmp/slurm.conf
stop() {
  scontrol shutdown > /dev/null 2>&1 || true
  for d in slurmctld slurmd munged; do
    [[ -f $tmp/$d.pid ]] || continue
    pid=$(cat "$tmp/$d.pid")
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill "$pid" 2> /dev/null || true
  done
}
trap 'stop; rm -rf "$tmp"' EXIT

# munge with its own key and socket, so that a system munged (if any) is left alone.
mungekey -c -k "$tmp/munge.key"
chmod 600 "$tmp/munge.key"
munged --force --socket="$tmp/munge.sock" --key-file="$tmp/munge.key" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge.seed" || fail "munged did not start"
port=$((20000 + $$ % 20000))
node=$(hostname -s)
cat > "$SLURM_CONF" <<CONF
ClusterName=sphdroptest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 100); do sinfo -h -o %t 2> /dev/null | grep -q idle && break; sleep 0.1; done
sinfo -h -o %t | grep -q idle || fail "the node did not come up: $(sinfo 2>&1)"

coarse=(study wall-viscosity --dim 2 --quiet --set dx=0.2e-3 --threads 1)
plan=$tmp/plan
"$sphdrop" "${coarse[@]}" --out "$tmp/direct" > /dev/null 2>&1
"$sphdrop" "${coarse[@]}" --plan "$plan" > /dev/null
timeout 300 sbatch --wait --quiet "$plan/slurm-array.sh" || fail "the array job failed"
[[ $(ls "$plan"/slurm-*.out | wc -l) -eq 3 ]] || fail "expected 3 array tasks' logs"
touch "$tmp/before-resubmit"
timeout 300 sbatch --wait --quiet "$plan/slurm-array.sh" || fail "the resubmitted array failed"
[[ -z $(find "$plan" -name summary.json -newer "$tmp/before-resubmit") ]] || fail "a resubmitted array ran finished units again"
stop
trap 'rm -rf "$tmp"' EXIT

"$sphdrop" collect "$plan" > /dev/null 2>&1 || fail "collect exited $?"
cmp "$tmp/direct/wall_viscosity.csv" "$plan/wall_viscosity.csv" || fail "wall_viscosity.csv differs from the direct study's"
sum() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['checksum'])" "$1/summary.json"; }
for u in nu_wall_0.01 nu_wall_0.0001 nu_wall_1e-06; do
  [[ $(sum "$tmp/direct/$u") == $(sum "$plan/$u") ]] || fail "unit $u: checksum differs"
done
echo "ok: the wall-viscosity study under a single-node Slurm is the direct study"
