#!/usr/bin/env bash
# Starts a real one-node Slurm cluster on this machine for the Slurm back-end tests (tests/slurm/README.md):
# installs slurm-wlm and munge from Debian when missing, writes a localhost slurm.conf with this machine's CPUs
# and memory, starts munged, slurmctld and slurmd as root, and waits until `sinfo` shows the node idle.
# Everything (config, munge key and socket, state, spool, logs, pid files) lives in one directory, so the
# cluster touches nothing of a real Slurm installation: commands find it through SLURM_CONF.
#
#   tests/slurm/start_cluster.sh [DIR]        DIR defaults to $PSL_SLURM_DIR or /tmp/psl-slurm
#   . DIR/env.sh                             sets SLURM_CONF for sbatch, squeue, scontrol, ...
#   tests/slurm/stop_cluster.sh [DIR]
#
# Ports: $PSL_SLURM_PORT (slurmctld, default 16817) and the next one (slurmd).
set -euo pipefail

DIR=${1:-${PSL_SLURM_DIR:-/tmp/psl-slurm}}
PORT=${PSL_SLURM_PORT:-16817}
NODE=pslnode

log() { echo "start_cluster: $*" >&2; }
die() { log "$*"; exit 1; }

install_packages() {
  local missing=()
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing ${missing[*]} from Debian"
  local sudo=""; [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq
  # policy-rc.d keeps the packages' own services from starting: this script starts its own.
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Slurm checks that SlurmctldHost names this machine, so the short host name is used there.
write_conf() {
  local cpus mem_mb
  cpus=$(nproc)
  mem_mb=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10 ))
  cat > "$DIR/slurm.conf" <<CONF
# Written by tests/slurm/start_cluster.sh: a one-node test cluster on localhost.
ClusterName=psltest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
# cred_expire: how long a requeued job waits before it may start again (default 120 s; short for tests).
AuthInfo=socket=$DIR/munge/munge.socket,cred_expire=10
CredType=cred/munge
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups in a sandbox: processes are tracked by their parent links, tasks are not confined.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/log/jobcomp.txt
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
# Scheduling passes every few seconds (defaults: 60 s main, 30 s backfill), so requeued tasks start soon.
SchedulerParameters=sched_interval=5,bf_interval=5
ReturnToService=2
JobRequeue=1
KillWait=30
MinJobAge=300
SlurmdTimeout=60
InactiveLimit=0
NodeName=$NODE NodeAddr=127.0.0.1 NodeHostname=$(hostname -s) CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
CONF
  echo "export SLURM_CONF=$DIR/slurm.conf" > "$DIR/env.sh"
}

start_munge() {
  [ -f "$DIR/munge/munge.key" ] || dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$DIR/munge/munge.key"
  munged --force --key-file="$DIR/munge/munge.key" --socket="$DIR/munge/munge.socket" \
    --pid-file="$DIR/run/munged.pid" --log-file="$DIR/log/munged.log" --seed-file="$DIR/munge/munged.seed"
  munge --socket="$DIR/munge/munge.socket" -n | unmunge --socket="$DIR/munge/munge.socket" >/dev/null \
    || die "munged does not answer (log: $DIR/log/munged.log)"
}

wait_idle() {
  local state=""
  for _ in $(seq 1 120); do
    state=$(sinfo -h -n "$NODE" -o %t 2>/dev/null || true)
    [ "$state" = idle ] && return 0
    sleep 0.5
  done
  die "node $NODE is '$state', not idle, after 60 s (logs: $DIR/log/)"
}

main() {
  install_packages
  if [ -f "$DIR/run/slurmctld.pid" ] && kill -0 "$(cat "$DIR/run/slurmctld.pid")" 2>/dev/null; then
    die "a cluster already runs from $DIR (stop it with tests/slurm/stop_cluster.sh $DIR)"
  fi
  rm -rf "$DIR/state" "$DIR/spool" "$DIR/run"
  mkdir -p "$DIR"/{munge,state,spool,run,log}
  chmod 0755 "$DIR"; chmod 0700 "$DIR/munge"
  write_conf
  export SLURM_CONF=$DIR/slurm.conf
  start_munge
  slurmctld -i   # -i: ignore state files of an earlier cluster in this directory
  slurmd -N "$NODE"
  wait_idle
  log "cluster up: $(sinfo -h -o '%P %D %C %t') (SLURM_CONF=$SLURM_CONF)"
}

main
