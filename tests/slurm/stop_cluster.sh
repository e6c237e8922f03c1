#!/usr/bin/env bash
# Stops the test cluster that tests/slurm/start_cluster.sh started from DIR: cancels its jobs, then ends slurmd,
# slurmctld and munged by the pids in DIR/run/, waiting for each to exit.
#   tests/slurm/stop_cluster.sh [DIR]     DIR defaults to $PSL_SLURM_DIR or /tmp/psl-slurm
set -uo pipefail

DIR=${1:-${PSL_SLURM_DIR:-/tmp/psl-slurm}}
[ -f "$DIR/slurm.conf" ] || { echo "stop_cluster: no cluster in $DIR" >&2; exit 0; }
export SLURM_CONF=$DIR/slurm.conf
scancel --full --quiet --user=root 2>/dev/null || true

stop() {  # name pidfile
  local pid
  [ -f "$2" ] || return 0
  pid=$(cat "$2")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid"
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid"
  fi
  rm -f "$2"
  echo "stop_cluster: $1 stopped" >&2
}

stop slurmd "$DIR/run/slurmd.pid"
stop slurmctld "$DIR/run/slurmctld.pid"
stop munged "$DIR/run/munged.pid"
