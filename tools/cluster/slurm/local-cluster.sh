#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, for the CI test and the
# shard benchmark. No systemd here: munged runs as the munge user, slurmctld
# and slurmd as root with a config under DIR. Ports come from DIR's name so
# that two clusters never collide.
#
#   tools/cluster/slurm/local-cluster.sh start DIR    # prints "export SLURM_CONF=DIR/slurm.conf"
#   tools/cluster/slurm/local-cluster.sh stop DIR     # kills the daemons by their pids
set -euo pipefail
cmd=${1:?usage: local-cluster.sh start|stop DIR}
dir=$(realpath -m "${2:?usage: local-cluster.sh start|stop DIR}")

stop() {
  for pid_file in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"; do
    [ -f "$pid_file" ] || continue
    pid=$(cat "$pid_file")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pid_file"
  done
}

start() {
  for tool in munged slurmctld slurmd sbatch sinfo; do
    command -v "$tool" >/dev/null || { echo "local-cluster: $tool not found (install slurm-wlm and munge)" >&2; exit 77; }
  done
  [ "$(id -u)" -eq 0 ] || { echo "local-cluster: slurmd must run as root" >&2; exit 77; }
  mkdir -p "$dir/state" "$dir/spool"
  local host base
  host=$(hostname)
  base=$(( 20000 + $(printf '%s' "$dir" | cksum | cut -d' ' -f1) % 20000 ))
  # munge: reuse a running daemon, else start one of our own. Its pid file
  # goes under /run/munge, since the munge user may not be able to enter DIR
  # (mktemp -d makes it 0700).
  if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    [ -f /etc/munge/munge.key ] || /usr/sbin/mungekey --create >/dev/null 2>&1 || true
    install -d -o munge -g munge -m 0755 /run/munge
    local munge_pid=/run/munge/agpush-$base.pid
    runuser -u munge -- /usr/sbin/munged --force --pid-file="$munge_pid"
    cp "$munge_pid" "$dir/munged.pid"
    for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
    munge -n 2>/dev/null | unmunge >/dev/null 2>&1 || {
      echo "local-cluster: munged started but does not answer; see its log under /var/log/munge" >&2
      stop
      exit 1
    }
  fi
  cat > "$dir/slurm.conf" <<CONF
ClusterName=agpush
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  /usr/sbin/slurmctld -f "$SLURM_CONF"
  /usr/sbin/slurmd -f "$SLURM_CONF"
  for _ in $(seq 100); do
    sinfo -h -o %t 2>/dev/null | grep -q idle && { echo "export SLURM_CONF=$SLURM_CONF"; return 0; }
    sleep 0.2
  done
  echo "local-cluster: the node never became idle; logs in $dir" >&2
  stop
  exit 1
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) echo "local-cluster: unknown command '$cmd'" >&2; exit 1 ;;
esac
