#!/bin/bash
# A single-node Slurm cluster in a folder, for trying suite.sbatch and for the tests:
#
#   bash scripts/slurm/cluster.sh start DIR   # munged (if not running), slurmctld, slurmd
#   SLURM_CONF=DIR/slurm.conf sbatch --array=0-3 --wait scripts/slurm/suite.sbatch ...
#   bash scripts/slurm/cluster.sh stop DIR
#
# Needs Debian's slurm-wlm and munge packages and root (SlurmUser=root). One node with this
# machine's short hostname and CPUs, one default partition, proctrack/linuxproc, task/none.
# SLURM_PORT (default 6817) sets slurmctld's port; slurmd takes the next one.
set -euo pipefail
cmd=${1:?usage: cluster.sh start|stop DIR}
dir=$(realpath -m "${2:?usage: cluster.sh start|stop DIR}")
case "$cmd" in
start)
  for tool in munged slurmctld slurmd sbatch; do
    command -v "$tool" >/dev/null || { echo "cluster.sh: $tool is missing (apt-get install slurm-wlm munge)" >&2; exit 3; }
  done
  [ "$(id -u)" -eq 0 ] || { echo "cluster.sh: needs root (SlurmUser=root)" >&2; exit 3; }
  mkdir -p "$dir/state" "$dir/spool"
  host=$(hostname -s)
  port=${SLURM_PORT:-6817}
  cat > "$dir/slurm.conf" <<CONF
ClusterName=coplan
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  if ! pgrep -x munged >/dev/null; then
    mkdir -p /run/munge && chown munge:munge /run/munge
    [ -s /etc/munge/munge.key ] || { mungekey --create 2>/dev/null || create-munge-key -f; chown munge:munge /etc/munge/munge.key; }
    su -s /bin/sh munge -c munged
  fi
  slurmctld -f "$dir/slurm.conf"
  slurmd -f "$dir/slurm.conf"
  # Ready when the node is idle.
  for _ in $(seq 1 100); do
    if SLURM_CONF="$dir/slurm.conf" sinfo -h -o %T 2>/dev/null | grep -q idle; then exit 0; fi
    sleep 0.2
  done
  echo "cluster.sh: the node did not come up; see $dir/slurmctld.log and $dir/slurmd.log" >&2
  exit 1
  ;;
stop)
  for pid in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
    [ -s "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true
  done
  ;;
*) echo "usage: cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
