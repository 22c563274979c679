#!/usr/bin/env bash
# A private, single-node Slurm on this machine, for the cluster round-trip test: freefloat writes
# sbatch job-array scripts for Monte Carlo campaigns, and CI submits them to a REAL Slurm (Debian's
# slurmctld + slurmd + munge, installed by scripts/setup.sh) to see them run, merge and finish.
#
#   scripts/slurm-local.sh start    # config, munged, slurmctld, slurmd; waits until the node is idle
#   export SLURM_CONF=/tmp/freefloat-slurm/slurm.conf   # `start` prints this line: eval it or copy it
#   sbatch ... / squeue / sinfo / scontrol ...           # all need SLURM_CONF to reach this Slurm
#   scripts/slurm-local.sh status   # running or not (sinfo); exit 0 when the node answers
#   scripts/slurm-local.sh stop     # stops the daemons that `start` started (pid files); idempotent
#
# Everything lives under one state directory, FREEFLOAT_SLURM_DIR (default /tmp/freefloat-slurm):
# slurm.conf, the munge key and socket, the controller's state, slurmd's spool, pid files and logs
# (log/). Nothing in /etc is read or written, and no system munged or Slurm is touched: the client
# commands find this cluster only through SLURM_CONF (the munge socket is named in its AuthInfo).
# The node is this host (short hostname, CPUs and RealMemory from `slurmd -C`, address 127.0.0.1),
# in one partition `debug`; no accounting database, no cgroups (proctrack/linuxproc, task/none),
# so it runs in a container or VM without systemd. Daemons run as the calling user (root in CI).
# Job state survives stop/start; `stop` then `rm -rf "$FREEFLOAT_SLURM_DIR"` starts afresh.
#
# Environment: FREEFLOAT_SLURM_DIR (state directory), FREEFLOAT_SLURM_TIMEOUT (seconds `start`
# waits for the idle node, default 30), FREEFLOAT_SLURMCTLD_PORT / FREEFLOAT_SLURMD_PORT (default
# 6817 / 6818, Slurm's own: change them if another Slurm runs here).
#
# Exit codes of `start`: 0 running (also when it already was); 77 Slurm cannot run here (not
# installed, or slurmd fails to start or register): one line on stdout says why, so a test can
# skip with that reason; 1 any other failure (munged or slurmctld), with the daemon logs' tails.
set -euo pipefail

DIR=${FREEFLOAT_SLURM_DIR:-/tmp/freefloat-slurm}
TIMEOUT=${FREEFLOAT_SLURM_TIMEOUT:-30}
CTLD_PORT=${FREEFLOAT_SLURMCTLD_PORT:-6817}
SLURMD_PORT=${FREEFLOAT_SLURMD_PORT:-6818}
CONF=$DIR/slurm.conf
MUNGE_DIR=$DIR/munge
MUNGE_SOCKET=$MUNGE_DIR/munge.socket
export SLURM_CONF=$CONF

# pid files, one per daemon, and the process name each must have (a stale pid may be reused)
pidfile() {
  case $1 in
    munged) echo "$MUNGE_DIR/munged.pid" ;;
    *) echo "$DIR/run/$1.pid" ;;
  esac
}

# The pid of daemon $1 if the pid file names a live process of that name, else nothing.
running_pid() {
  local f pid
  f=$(pidfile "$1")
  [ -r "$f" ] || return 0
  pid=$(tr -dc '0-9' <"$f")
  [ -n "$pid" ] || return 0
  [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$1" ] && alive "$pid" && echo "$pid"
  return 0
}

# Whether process $1 exists and is no zombie (here PID 1 may take seconds to reap the dead).
alive() {
  local stat
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  stat=${stat##*) }
  [ "${stat%% *}" != Z ]
}

log_tails() {
  local f
  for f in "$MUNGE_DIR/munged.log" "$DIR"/log/*; do
    [ -s "$f" ] || continue
    echo "--- tail of $f" >&2
    tail -n 15 "$f" >&2
  done
}

# The last fatal or error line of a daemon's logs ($1: slurmd or slurmctld), without the
# PMIx plugin's (PMIx is not installed and MpiDefault=none, but 22.05 loads every mpi plugin and
# logs that one failing) and other harmless ones.
daemon_error() {
  grep -hiE 'fatal|error' "$DIR/log/$1.stderr" "$DIR/log/$1.log" 2>/dev/null |
    grep -viE 'pmix|MPI: Cannot create context|hwloc|Domain socket directory|state file|NOTE: Trying backup' |
    tail -n 1 || true
}

die() { # exit code, message
  echo "slurm-local: $2" >&2
  log_tails
  exit "$1"
}

# Exit 77 with a one-line reason on stdout (the line a test prints when it skips).
skip() {
  echo "slurm-local: SKIP: $1"
  log_tails
  exit 77
}

node_name() { hostname -s; }

# The node's state as sinfo says it (idle, down*, ...), or nothing when slurmctld does not answer.
node_state() {
  timeout 10 sinfo -h -n "$(node_name)" -o '%T' 2>/dev/null | head -n 1 || true
}

write_conf() {
  local node cpus mem hw
  node=$(node_name)
  # e.g. "NodeName=vm CPUs=2 Boards=1 SocketsPerBoard=1 CoresPerSocket=2 ThreadsPerCore=1
  # RealMemory=24105": the node line takes all but the name and Boards (implied by the rest)
  hw=$(slurmd -C | head -n 1)
  cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$hw")
  mem=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$hw")
  if [ -z "$cpus" ] || [ -z "$mem" ]; then
    skip "slurmd -C did not report CPUs and RealMemory: '$hw'"
  fi
  hw=$(sed -e 's/^NodeName=[^ ]* *//' -e 's/Boards=[0-9]* *//' <<<"$hw")
  cat >"$CONF.new" <<EOF
# Written by scripts/slurm-local.sh start; rewritten on every start (edit the script, not this).
ClusterName=freefloat
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$MUNGE_SOCKET
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$DIR/plugstack.conf
# no cgroups, no accounting, no MPI: what runs in a container or a VM without systemd
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
# one task per CPU, so an array's tasks run side by side
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# schedule a freed CPU's next job at the next 1 s tick, not up to 3 s later: 6 one-second tasks
# two at a time plus a merge take ~5 s instead of ~12 s
SchedulerParameters=batch_sched_delay=0
# the node comes back by itself after a stop/start
ReturnToService=2
MailProg=/bin/true
# Slurm's default, as on most clusters: a job whose dependency can never be met (afterok on a
# failed job) stays PENDING with Reason=DependencyNeverSatisfied until cancelled; a job submitted
# with --kill-on-invalid-dep=yes is cancelled instead (DependencyParameters=kill_invalid_depend
# would make that the default)
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node $hw State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  mv "$CONF.new" "$CONF"
  : >"$DIR/plugstack.conf"
}

start_munged() {
  [ -n "$(running_pid munged)" ] && return 0
  if [ ! -s "$MUNGE_DIR/munge.key" ]; then
    mungekey --create --keyfile="$MUNGE_DIR/munge.key" 2>/dev/null ||
      dd if=/dev/urandom of="$MUNGE_DIR/munge.key" bs=1 count=1024 status=none
    chmod 600 "$MUNGE_DIR/munge.key"
  fi
  rm -f "$MUNGE_SOCKET" "$MUNGE_SOCKET.lock"
  munged --socket="$MUNGE_SOCKET" --key-file="$MUNGE_DIR/munge.key" \
    --pid-file="$MUNGE_DIR/munged.pid" --log-file="$MUNGE_DIR/munged.log" \
    --seed-file="$MUNGE_DIR/munged.seed" </dev/null >"$DIR/log/munged.stderr" 2>&1 ||
    die 1 "munged did not start (log/munged.stderr)"
  for _ in $(seq 50); do
    munge -n -S "$MUNGE_SOCKET" 2>/dev/null | unmunge -S "$MUNGE_SOCKET" >/dev/null 2>&1 && return 0
    sleep 0.1
  done
  die 1 "munged does not answer on $MUNGE_SOCKET"
}

start_slurmctld() {
  [ -n "$(running_pid slurmctld)" ] && return 0
  # -i: ignore state files it cannot read (left by a killed run) rather than refuse to start
  slurmctld -i -f "$CONF" </dev/null >"$DIR/log/slurmctld.stderr" 2>&1 ||
    die 1 "slurmctld did not start: $(daemon_error slurmctld)"
}

start_slurmd() {
  [ -n "$(running_pid slurmd)" ] && return 0
  slurmd -f "$CONF" -N "$(node_name)" </dev/null >"$DIR/log/slurmd.stderr" 2>&1 ||
    skip "slurmd cannot start here: $(daemon_error slurmd)"
}

cmd_start() {
  local t0=$SECONDS missing="" b
  for b in munged mungekey slurmctld slurmd sinfo sbatch; do
    command -v "$b" >/dev/null || missing+=" $b"
  done
  [ -z "$missing" ] || skip "not installed:$missing (scripts/setup.sh installs slurmctld, slurmd, slurm-client, munge)"

  mkdir -p "$DIR"/{state,spool,run,log} "$MUNGE_DIR"
  chmod 755 "$DIR"
  chmod 755 "$MUNGE_DIR" # munged wants its socket directory searchable by all; the key is 0600
  write_conf

  start_munged
  start_slurmctld
  local state=""
  for _ in $(seq 50); do # the controller answers within a second or two
    [ -n "$(running_pid slurmctld)" ] || { sleep 0.5; [ -n "$(running_pid slurmctld)" ] ||
      die 1 "slurmctld exited: $(daemon_error slurmctld)"; }
    state=$(node_state)
    [ -n "$state" ] && break
    sleep 0.2
  done
  start_slurmd

  while :; do
    state=$(node_state)
    case $state in
      # (a slurmctld that outlived slurmd says idle until SlurmdTimeout: slurmd must run too)
      idle | mixed | allocated | completing) [ -n "$(running_pid slurmd)" ] && break ;;
    esac
    [ -n "$(running_pid slurmd)" ] || { sleep 0.5; [ -n "$(running_pid slurmd)" ] ||
      skip "slurmd exited: $(daemon_error slurmd)"; }
    [ -n "$(running_pid slurmctld)" ] || die 1 "slurmctld exited: $(daemon_error slurmctld)"
    if [ $((SECONDS - t0)) -ge "$TIMEOUT" ]; then
      skip "node $(node_name) not idle after ${TIMEOUT} s (state: ${state:-no answer from slurmctld})"
    fi
    sleep 0.5
  done
  echo "slurm-local: node $(node_name) $state after $((SECONDS - t0)) s; state in $DIR"
  echo "export SLURM_CONF=$CONF"
}

stop_one() { # name: SIGTERM, up to 15 s, then SIGKILL; removes its pid file
  local pid
  pid=$(running_pid "$1")
  if [ -n "$pid" ]; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 150); do
      alive "$pid" || break
      sleep 0.1
    done
    if alive "$pid"; then
      echo "slurm-local: $1 ($pid) ignored SIGTERM for 15 s: SIGKILL" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
    echo "slurm-local: stopped $1 ($pid)"
  fi
  rm -f "$(pidfile "$1")"
}

# The pids of the slurmstepd processes of this cluster (their environment names our SLURM_CONF)
# and all their descendants: the jobs' processes.
job_pids() {
  local p steps="" all="" kids
  for p in /proc/[0-9]*; do
    [ "$(cat "$p/comm" 2>/dev/null)" = slurmstepd ] || continue
    { tr '\0' '\n' <"$p/environ"; } 2>/dev/null | grep -qxF "SLURM_CONF=$CONF" && steps+=" ${p#/proc/}"
  done
  while [ -n "$steps" ]; do
    all+=" $steps"
    kids=""
    for p in $steps; do
      kids+=" $(cat "/proc/$p/task/"*/children 2>/dev/null | tr '\n' ' ')"
    done
    steps=$(tr -s ' ' <<<"$kids" | sed 's/^ //; s/ $//')
  done
  echo "$all"
}

# Jobs outlive slurmd (their slurmstepd goes on, and a new slurmd takes them back): a stopped
# test cluster must leave nothing running, so cancel every job first, while the daemons still
# answer, and kill whatever of the jobs is left after that.
cancel_jobs() {
  local ids pids
  if [ -n "$(running_pid slurmctld)" ]; then
    ids=$(timeout 10 squeue -h -o '%F' 2>/dev/null | sort -u | tr '\n' ' ' || true)
    if [ -n "${ids// /}" ]; then
      echo "slurm-local: cancelling jobs $ids"
      # shellcheck disable=SC2086 # one argument per job id
      timeout 10 scancel $ids 2>/dev/null || true
      for _ in $(seq 100); do
        [ -z "$(timeout 10 squeue -h -t R,CG,S -o '%i' 2>/dev/null || true)" ] && break
        sleep 0.2
      done
    fi
  fi
  for _ in $(seq 50); do
    [ -z "$(job_pids | tr -d ' ')" ] && return 0
    sleep 0.2
  done
  pids=$(job_pids)
  echo "slurm-local: killing what is left of the jobs:$pids" >&2
  # shellcheck disable=SC2086 # one argument per pid
  kill -KILL $pids 2>/dev/null || true
}

cmd_stop() {
  cancel_jobs
  stop_one slurmd
  stop_one slurmctld
  stop_one munged
}

cmd_status() {
  local d pid up=1
  for d in munged slurmctld slurmd; do
    pid=$(running_pid "$d")
    if [ -n "$pid" ]; then echo "$d: running ($pid)"; else echo "$d: not running"; up=0; fi
  done
  if [ -r "$CONF" ] && timeout 10 sinfo 2>/dev/null; then
    [ $up -eq 1 ] && echo "export SLURM_CONF=$CONF"
    return 0
  fi
  echo "slurm-local: not running (state directory $DIR)"
  return 1
}

case ${1:-} in
  start) cmd_start ;;
  stop) cmd_stop ;;
  status) cmd_status ;;
  *)
    echo "usage: $0 start|stop|status   (state in \$FREEFLOAT_SLURM_DIR, default /tmp/freefloat-slurm)" >&2
    exit 2
    ;;
esac
