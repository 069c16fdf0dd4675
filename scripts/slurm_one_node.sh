#!/usr/bin/env bash
# A one-node Slurm cluster for tests (Debian's slurm-wlm): munged, slurmctld and
# slurmd configured in a folder of their own (SLURM_CONF), COMMAND run against
# it, then the daemons this script started stopped again.
#
#   scripts/slurm_one_node.sh DIR COMMAND...
#
# Exits 77 (CTest's skip code) without slurm-wlm or without root (slurmd and
# munged need it), else with COMMAND's status.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 DIR COMMAND..." >&2
  exit 2
fi
dir=$(mkdir -p "$1" && cd "$1" && pwd)
shift
for tool in slurmctld slurmd munged sbatch sinfo; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "slurm_one_node: $tool not found: install slurm-wlm (scripts/install-deps.sh)" >&2
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm_one_node: slurmd and munged need root" >&2
  exit 77
fi

mkdir -p "$dir/state" "$dir/spool" "$dir/log"
host=$(hostname -s)
cat >"$dir/slurm.conf" <<EOF
ClusterName=scout-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$dir/slurm.conf"

pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  # Until they are gone, so that a next cluster finds the ports free.
  for _ in $(seq 1 40); do
    alive=0
    for pid in "${pids[@]}"; do
      if kill -0 "$pid" 2>/dev/null && ! grep -q '^State:.*Z' "/proc/$pid/status" 2>/dev/null; then
        alive=1
      fi
    done
    [ "$alive" -eq 0 ] && break
    sleep 0.25
  done
}
trap stop EXIT

if ! munge -n >/dev/null 2>&1; then
  mkdir -p /run/munge
  chown munge:munge /run/munge
  su -s /bin/sh munge -c /usr/sbin/munged
  sleep 1
  pids+=("$(cat /run/munge/munged.pid)")
fi
slurmctld -f "$SLURM_CONF"
sleep 1
pids+=("$(cat "$dir/slurmctld.pid")")
slurmd -f "$SLURM_CONF"
sleep 1
pids+=("$(cat "$dir/slurmd.pid")")
for _ in $(seq 1 60); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then break; fi
  sleep 0.5
done
if ! sinfo -h -o %T | grep -q idle; then
  echo "slurm_one_node: the node did not come up (logs in $dir/log)" >&2
  exit 1
fi
"$@"
