#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, every file under one folder: for trying
# `autoscan experiment run --slurm` without a cluster, and for the tests.
#
#   bash tools/slurm-local.sh start DIR [CPUS]   starts munged, slurmctld and slurmd; prints the
#                                                 line to export (SLURM_CONF=DIR/slurm.conf)
#   bash tools/slurm-local.sh stop DIR            stops the three by the pids in DIR/*.pid
#
# Needs Debian's slurm-wlm and munge (bash tools/setup.sh installs them). Run as root (slurmd
# starts the tasks as the submitting user) or as a user who may run the daemons.
set -euo pipefail

usage() { echo "usage: $0 start DIR [CPUS] | stop DIR" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
action=$1
dir=$(realpath -m "$2")

# slurmd needs the cgroup hierarchies on /sys/fs/cgroup; a chroot or a bare container may have
# none there. As root they are mounted as this process's own /proc/self/cgroup lists them (v1
# controllers, or the v2 tree), recorded in DIR/cgroup-mounts and unmounted by stop.
ensure_cgroups() {
  [[ -e /sys/fs/cgroup/cgroup.controllers ]] || mountpoint -q /sys/fs/cgroup/memory ||
    mountpoint -q /sys/fs/cgroup/systemd && return 0
  if [[ $(id -u) -ne 0 ]]; then
    echo "$0: slurmd needs the cgroup filesystem on /sys/fs/cgroup and none is mounted; mount it as root" >&2
    exit 2
  fi
  local mounts=() controllers
  if grep -qv '^0::' /proc/self/cgroup; then
    mount -t tmpfs -o mode=755 autoscan-cgroups /sys/fs/cgroup && mounts+=(/sys/fs/cgroup)
    while IFS=: read -r _ controllers _; do
      [[ -n $controllers ]] || continue
      local where=/sys/fs/cgroup/${controllers#name=}
      mkdir -p "$where"
      if [[ $controllers == name=* ]]; then
        mount -t cgroup -o "none,$controllers" cgroup "$where"
      else
        mount -t cgroup -o "$controllers" cgroup "$where"
      fi
      mounts+=("$where")
    done < /proc/self/cgroup
  else
    mount -t cgroup2 none /sys/fs/cgroup && mounts+=(/sys/fs/cgroup)
  fi
  printf '%s\n' "${mounts[@]}" > "$dir/cgroup-mounts"
  echo "$0: mounted the cgroup hierarchies on /sys/fs/cgroup for slurmd (none were there)" >&2
}

stop() {
  local name pid
  for name in slurmd slurmctld munged; do
    [[ -f "$dir/$name.pid" ]] || continue
    pid=$(cat "$dir/$name.pid")
    if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$dir/$name.pid"
  done
  if [[ -f "$dir/cgroup-mounts" ]]; then  # what start mounted, the last first
    tac "$dir/cgroup-mounts" | while read -r where; do umount "$where" 2>/dev/null || true; done
    rm -f "$dir/cgroup-mounts"
  fi
}

wait_for() {  # wait_for SECONDS COMMAND...: until the command succeeds
  local tries=$(( $1 * 10 )); shift
  for _ in $(seq "$tries"); do "$@" >/dev/null 2>&1 && return 0; sleep 0.1; done
  return 1
}

start() {
  local cpus=${1:-$(nproc)}
  for tool in munged slurmctld slurmd; do
    command -v "$tool" >/dev/null || { echo "$0: $tool not found: install slurm-wlm and munge (bash tools/setup.sh)" >&2; exit 2; }
  done
  mkdir -p "$dir"/{munge,spool,state,log}
  ensure_cgroups
  local host memory user
  host=$(hostname -s)
  memory=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)  # below the real memory
  user=$(id -un)
  # munge: a key of its own, its socket folder 0755, everything owned by the user running it.
  local munge_user=$user
  if [[ $(id -u) -eq 0 ]] && id munge >/dev/null 2>&1; then munge_user=munge; fi
  head -c 1024 /dev/urandom > "$dir/munge/munge.key"
  chmod 0600 "$dir/munge/munge.key"
  chmod 0755 "$dir/munge"
  chown -R "$munge_user" "$dir/munge"
  local as_munge=()
  [[ $munge_user != "$user" ]] && as_munge=(runuser -u "$munge_user" --)
  "${as_munge[@]}" munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" --force
  wait_for 10 test -s "$dir/munge/munged.pid" || { echo "$0: munged did not start ($dir/munge/munged.log)" >&2; exit 1; }
  cp "$dir/munge/munged.pid" "$dir/munged.pid"

  cat > "$dir/slurm.conf" <<CONF
ClusterName=autoscan-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmctldPort=$(( 20000 + RANDOM % 20000 ))
SlurmdPort=$(( 40000 + RANDOM % 20000 ))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MailProg=/bin/true
ReturnToService=2
MaxArraySize=100001
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  # Without systemd (a container, a chroot) slurmd makes its cgroup folders itself.
  printf 'CgroupPlugin=autodetect\nIgnoreSystemdOnFailure=yes\n' > "$dir/cgroup.conf"
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$dir/slurm.conf" -i
  wait_for 20 scontrol ping || { echo "$0: slurmctld did not answer ($dir/log/slurmctld.log)" >&2; stop; exit 1; }
  slurmd -f "$dir/slurm.conf" -N "$host"
  wait_for 30 bash -c "sinfo -h -o %T | grep -q idle" || { echo "$0: the node did not come up ($dir/log/slurmd.log)" >&2; stop; exit 1; }
  echo "export SLURM_CONF=$dir/slurm.conf"
}

case $action in
  start) start "${3:-}" ;;
  stop) stop ;;
  *) usage ;;
esac
