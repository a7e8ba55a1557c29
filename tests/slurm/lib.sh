# shellcheck shell=bash
# A private one-node Slurm cluster on this machine, for tests (sourced, not run).
#
#   source tests/slurm/lib.sh
#   slurm_up              # installs (apt, once), writes the config, starts munged/slurmctld/slurmd,
#                         # waits for the node to be idle; sets a trap that stops every daemon again
#   id=$(slurm_submit --array=0-3 job.sh)
#   slurm_wait "$id"      # polls squeue until every task of the job has ended
#   slurm_state "$id"     # COMPLETED, FAILED, ... one line per array task
#   slurm_down            # also run by the EXIT trap; safe to call twice
#
# Everything lives under one temp dir ($SLURM_HARNESS_DIR): config, munge key and socket, state,
# spool, logs. The daemons run directly (no systemd): `munged -F`, `slurmctld -D`, `slurmd -D` in
# the background, each remembered by its pid and stopped by that pid. Clients find the cluster
# through SLURM_CONF, so a system-wide Slurm or munge, if any, is left alone.
# Needs root (slurmd runs jobs as their user, and apt-get installs the packages).

SLURM_PACKAGES=(slurm-wlm munge)
SLURM_PORT_CTLD=${SLURM_PORT_CTLD:-16817}
SLURM_PORT_D=${SLURM_PORT_D:-16818}
SLURM_READY_TIMEOUT_S=${SLURM_READY_TIMEOUT_S:-90}

_slurm_log() { printf '[slurm] %s\n' "$*" >&2; }
_slurm_die() { _slurm_log "error: $*"; return 1; }
_slurm_now_ms() { date +%s%3N; }

# Installs Debian's slurm-wlm and munge with apt-get, only if a binary is missing.
slurm_install() {
  if command -v slurmctld >/dev/null && command -v slurmd >/dev/null \
    && command -v sbatch >/dev/null && command -v munged >/dev/null; then
    _slurm_log "slurm-wlm and munge already installed ($(slurmctld -V))"
    return 0
  fi
  [ "$(id -u)" = 0 ] || _slurm_die "installing slurm-wlm and munge needs root (uid is $(id -u))" || return 1
  _slurm_log "installing ${SLURM_PACKAGES[*]} with apt-get"
  local t0 rc=0 log=${SLURM_HARNESS_DIR:-/tmp}/apt-install.log policy=/usr/sbin/policy-rc.d made_policy=0
  t0=$(_slurm_now_ms)
  # The packages' scripts would start the system's munge/slurmd/slurmctld services (with systemd
  # or an init script). This harness runs its own daemons, so deny that for the install, as
  # containers do with policy-rc.d; an existing policy-rc.d is left as it is.
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\n# tests/slurm/lib.sh: no service starts during its install\nexit 101\n' >"$policy"
    chmod 0755 "$policy"
    made_policy=1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get update -qq >"$log" 2>&1 \
    && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      -o Dpkg::Options::=--force-confdef -o Dpkg::Options::=--force-confold \
      "${SLURM_PACKAGES[@]}" >>"$log" 2>&1 || rc=$?
  [ "$made_policy" = 0 ] || rm -f "$policy"
  if [ "$rc" != 0 ]; then
    tail -n 30 "$log" >&2
    _slurm_die "apt-get update/install ${SLURM_PACKAGES[*]} failed (exit $rc; log $log)"
    return 1
  fi
  SLURM_INSTALL_MS=$(( $(_slurm_now_ms) - t0 ))
  _slurm_log "installed in ${SLURM_INSTALL_MS} ms ($(slurmctld -V))"
}

# The settings every test cluster of this folder shares (lib.sh's one node, multinode.sh's
# several): daemons as root, authentication by the munge socket under $1, no cgroups, no
# accounting, scheduling within 0.2 s of a submit or an ended job (default 2 s: keeps the tests
# short), jobs kept 600 s after they end.
_slurm_conf_common() {
  local d=$1
  cat <<EOF
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge/munge.socket
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=sched_min_interval=200000,batch_sched_delay=0
MailProg=/bin/true
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldDebug=info
SlurmdDebug=info
InactiveLimit=0
MinJobAge=600
KillWait=5
EOF
}

# Writes slurm.conf for one node (this host, 2 CPUs or what nproc says, the memory it finds).
slurm_write_conf() {
  local d=$SLURM_HARNESS_DIR node cpus mem_mb
  node=$(hostname -s)
  cpus=$(nproc)
  mem_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  mkdir -p "$d/state" "$d/spool" "$d/log"
  cat >"$d/slurm.conf" <<EOF
# One-node test cluster written by tests/slurm/lib.sh
ClusterName=glidertest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$SLURM_PORT_CTLD
SlurmdPort=$SLURM_PORT_D
$(_slurm_conf_common "$d")
JobCompType=jobcomp/none
ReturnToService=2
DependencyParameters=kill_invalid_depend
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmdTimeout=60
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$d/slurm.conf
  SLURM_NODE=$node
}

# Starts a private munged with a fresh key and its own socket.
_slurm_start_munged() {
  local m=$SLURM_HARNESS_DIR/munge
  mkdir -p "$m"
  chmod 0755 "$m"  # munged: socket folder searchable by all, not writable by others
  dd if=/dev/urandom of="$m/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$m/munge.key"
  munged -F --key-file="$m/munge.key" --socket="$m/munge.socket" \
    --pid-file="$m/munged.pid" --log-file="$m/munged.log" --seed-file="$m/munged.seed" \
    >"$m/munged.out" 2>&1 &
  SLURM_PID_MUNGED=$!
  for _ in $(seq 1 100); do
    [ -S "$m/munge.socket" ] && munge -n --socket="$m/munge.socket" | unmunge --socket="$m/munge.socket" >/dev/null 2>&1 && return 0
    kill -0 "$SLURM_PID_MUNGED" 2>/dev/null || break
    sleep 0.1
  done
  cat "$m/munged.out" "$m/munged.log" >&2 2>/dev/null
  _slurm_die "munged did not come up (socket $m/munge.socket)"
}

# Stops one daemon by its pid: TERM, then KILL after a grace period.
_slurm_stop_pid() {
  local name=$1 pid=$2
  [ -n "$pid" ] || return 0
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null
  for _ in $(seq 1 50); do
    kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null; _slurm_log "stopped $name (pid $pid)"; return 0; }
    sleep 0.2
  done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  _slurm_log "killed $name (pid $pid) after 10 s"
}

# Starts the cluster and waits until the node is idle. Sets the EXIT trap that stops it.
slurm_up() {
  [ "$(id -u)" = 0 ] || _slurm_die "a private Slurm cluster needs root (uid is $(id -u))" || return 1
  SLURM_HARNESS_DIR=${SLURM_HARNESS_DIR:-$(mktemp -d /tmp/glider-slurm.XXXXXX)}
  mkdir -p "$SLURM_HARNESS_DIR"
  chmod 0755 "$SLURM_HARNESS_DIR"  # munged wants its socket's folders searchable by all
  trap slurm_down EXIT
  trap 'exit 130' INT TERM
  slurm_install || return 1
  local t0; t0=$(_slurm_now_ms)
  slurm_write_conf
  _slurm_start_munged || return 1
  slurmctld -D -f "$SLURM_CONF" >"$SLURM_HARNESS_DIR/log/slurmctld.out" 2>&1 &
  SLURM_PID_CTLD=$!
  slurmd -D -f "$SLURM_CONF" -N "$SLURM_NODE" >"$SLURM_HARNESS_DIR/log/slurmd.out" 2>&1 &
  SLURM_PID_D=$!
  local deadline=$(( $(date +%s) + SLURM_READY_TIMEOUT_S )) state=""
  while [ "$(date +%s)" -lt "$deadline" ]; do
    kill -0 "$SLURM_PID_CTLD" 2>/dev/null || { slurm_dump_logs; _slurm_die "slurmctld exited during startup"; return 1; }
    kill -0 "$SLURM_PID_D" 2>/dev/null || { slurm_dump_logs; _slurm_die "slurmd exited during startup"; return 1; }
    state=$(sinfo -h -N -n "$SLURM_NODE" -o '%T' 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 0.5
  done
  if [ "$state" != idle ]; then
    slurm_dump_logs
    _slurm_die "node $SLURM_NODE not idle after ${SLURM_READY_TIMEOUT_S} s (state '${state:-none}')"
    return 1
  fi
  SLURM_STARTUP_MS=$(( $(_slurm_now_ms) - t0 ))
  _slurm_log "cluster up in ${SLURM_STARTUP_MS} ms: node $SLURM_NODE idle (dir $SLURM_HARNESS_DIR;" \
    "pids munged $SLURM_PID_MUNGED slurmctld $SLURM_PID_CTLD slurmd $SLURM_PID_D)"
}

# Cancels every job of the private cluster (all of them are this harness's: it has its own
# slurmctld, ports and state), waits for their steps to end, then stops slurmd, slurmctld, munged
# by their pids.
slurm_down() {
  local rc=$?
  trap - EXIT
  if [ -n "${SLURM_PID_CTLD:-}" ] && kill -0 "$SLURM_PID_CTLD" 2>/dev/null; then
    local jobs
    jobs=$(squeue -h -o '%F' 2>/dev/null | sort -u | tr '\n' ' ')
    if [ -n "${jobs// /}" ]; then
      _slurm_log "cancelling jobs still queued or running: $jobs"
      # shellcheck disable=SC2086
      scancel $jobs 2>/dev/null || true
      for _ in $(seq 1 100); do
        [ -z "$(squeue -h -t running,completing,configuring 2>/dev/null)" ] && break
        sleep 0.2
      done
    fi
  fi
  [ "$rc" = 0 ] || slurm_dump_logs
  _slurm_stop_pid slurmd "${SLURM_PID_D:-}"
  _slurm_stop_pid slurmctld "${SLURM_PID_CTLD:-}"
  _slurm_stop_pid munged "${SLURM_PID_MUNGED:-}"
  SLURM_PID_D='' SLURM_PID_CTLD='' SLURM_PID_MUNGED=''
  if [ -n "${SLURM_HARNESS_DIR:-}" ] && [ "${SLURM_KEEP_DIR:-0}" != 1 ]; then
    rm -rf "$SLURM_HARNESS_DIR"
  fi
  return "$rc"
}

slurm_dump_logs() {
  local f
  for f in "$SLURM_HARNESS_DIR"/log/*.log "$SLURM_HARNESS_DIR"/munge/munged.log; do
    [ -f "$f" ] || continue
    printf -- '--- %s (last 25 lines) ---\n' "$f" >&2
    tail -n 25 "$f" >&2
  done
}

# sbatch with the given arguments; prints the job id. (slurm_down cancels whatever is left.)
slurm_submit() {
  local out
  out=$(sbatch --parsable "$@") || _slurm_die "sbatch $* failed" || return 1
  echo "${out%%;*}"
}

# One line per task of job $1: "<jobid>[_<task>] <STATE>", ended tasks included (squeue -t all).
slurm_state() {
  squeue -h -r -t all -j "$1" -o '%i %T' 2>/dev/null
}

# Polls squeue until every task of each given job has ended (no sacct: there is no accounting).
# Fails if any did not end within SLURM_JOB_TIMEOUT_S (default 300).
slurm_wait() {
  local deadline=$(( $(date +%s) + ${SLURM_JOB_TIMEOUT_S:-300} )) id states
  for id in "$@"; do
    while :; do
      states=$(slurm_state "$id")
      if [ -n "$states" ] && ! grep -qE ' (PENDING|CONFIGURING|RUNNING|COMPLETING|SUSPENDED|REQUEUED|RESIZING|SIGNALING|STAGE_OUT)$' <<<"$states"; then
        break
      fi
      if [ "$(date +%s)" -ge "$deadline" ]; then
        printf '%s\n' "$states" >&2
        _slurm_die "job $id did not end within ${SLURM_JOB_TIMEOUT_S:-300} s"
        return 1
      fi
      sleep 0.5
    done
  done
}

# Waits for a study submitted by submit.sh (array $1, merge $2) and fails unless every task and
# the merge ended COMPLETED, showing the end of the jobs' logs in folder $3 if not.
slurm_wait_study() {
  local array=$1 merge=$2 logs=$3
  slurm_wait "$array" "$merge" || return 1
  slurm_expect_completed "$array" || { tail -n 20 "$logs"/* >&2; return 1; }
  slurm_expect_completed "$merge" || { tail -n 20 "$logs"/* >&2; return 1; }
}

# Fails unless every task of job $1 ended COMPLETED.
slurm_expect_completed() {
  local states; states=$(slurm_state "$1")
  if [ -z "$states" ] || grep -qv ' COMPLETED$' <<<"$states"; then
    printf '%s\n' "$states" >&2
    _slurm_die "job $1 did not complete: $(tr '\n' ' ' <<<"$states")"
    return 1
  fi
}
