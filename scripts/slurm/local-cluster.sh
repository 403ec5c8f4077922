#!/usr/bin/env bash
# A throwaway single-node Slurm cluster in one directory, for tests and trials on one machine:
# munged, slurmctld and slurmd with a generated slurm.conf, every state, spool, pid, socket
# and log file under DIR, free ports above 20000. No systemd and no cgroups needed
# (proctrack/linuxproc, task/none). Runs as root (SlurmUser=root) or as any user.
#
#   scripts/slurm/local-cluster.sh start DIR [CPUS]   # prints: export SLURM_CONF=DIR/slurm.conf
#   scripts/slurm/local-cluster.sh stop DIR           # stops the daemons it started, by PID
#
# Sourced, it defines exsim_cluster_start DIR [CPUS] and exsim_cluster_stop DIR.

exsim_cluster_free_port() {
  # A port above 20000 that nothing listens on (and the next one, for slurmd).
  local p
  for _ in $(seq 1 200); do
    p=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null &&
       ! (exec 3<>"/dev/tcp/127.0.0.1/$((p + 1))") 2>/dev/null; then
      echo "$p"
      return 0
    fi
  done
  return 1
}

exsim_cluster_wait() {  # exsim_cluster_wait SECONDS COMMAND...: true once COMMAND succeeds
  local deadline=$((SECONDS + $1))
  shift
  until "$@" >/dev/null 2>&1; do
    [ "$SECONDS" -ge "$deadline" ] && return 1
    sleep 0.2
  done
}

exsim_cluster_start() {
  local dir cpus port user host
  dir=$(cd "$1" && pwd) || return 1
  cpus=${2:-$(nproc)}
  user=$(id -un)
  host=$(hostname -s)
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge" "$dir/log"
  chmod 700 "$dir/munge"
  # munge: a fresh key and its own socket; slurm is pointed at that socket (AuthInfo).
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged -F -f --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munge.seed" >>"$dir/log/munged.out" 2>&1 &
  echo $! >"$dir/munged.pid"
  exsim_cluster_wait 10 test -S "$dir/munge/munge.socket" || {
    echo "local-cluster: munged did not start; see $dir/log/munged.log" >&2
    return 1
  }
  port=$(exsim_cluster_free_port) || { echo "local-cluster: no free port" >&2; return 1; }
  cat >"$dir/slurm.conf" <<CONF
ClusterName=exsim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/slurmd-%n
SlurmctldPidFile=$dir/slurmctld.pidfile
SlurmdPidFile=$dir/slurmd.pidfile
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MaxArraySize=1001
MinJobAge=600
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=exsim-node NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=exsim Nodes=exsim-node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -D -c -f "$dir/slurm.conf" >>"$dir/log/slurmctld.out" 2>&1 &
  echo $! >"$dir/slurmctld.pid"
  exsim_cluster_wait 20 scontrol ping || {
    echo "local-cluster: slurmctld did not answer; see $dir/log/slurmctld.log" >&2
    return 1
  }
  slurmd -D -N exsim-node -f "$dir/slurm.conf" >>"$dir/log/slurmd.out" 2>&1 &
  echo $! >"$dir/slurmd.pid"
  exsim_cluster_wait 30 sh -c 'sinfo -h -N -o %t | grep -qx idle' || {
    echo "local-cluster: the node did not come up idle; see $dir/log/slurmd.log" >&2
    return 1
  }
}

exsim_cluster_stop() {
  local dir=$1 name pid
  [ -d "$dir" ] || return 0
  # Jobs first (only this cluster's: SLURM_CONF points at it), then the daemons we started.
  if [ -f "$dir/slurm.conf" ] && [ -f "$dir/slurmctld.pid" ]; then
    SLURM_CONF="$dir/slurm.conf" timeout 5 scancel --full --quiet --user="$(id -un)" \
      >/dev/null 2>&1 || true
  fi
  for name in slurmd slurmctld munged; do
    [ -f "$dir/$name.pid" ] || continue
    pid=$(cat "$dir/$name.pid")
    if kill -0 "$pid" 2>/dev/null; then
      kill -TERM "$pid" 2>/dev/null || true
      for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
    fi
    rm -f "$dir/$name.pid"
  done
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  set -euo pipefail
  case "${1:-}" in
    start)
      exsim_cluster_start "$2" "${3:-}"
      echo "export SLURM_CONF=$(cd "$2" && pwd)/slurm.conf"
      ;;
    stop) exsim_cluster_stop "$2" ;;
    *) echo "usage: $0 start DIR [CPUS] | stop DIR" >&2; exit 2 ;;
  esac
fi
