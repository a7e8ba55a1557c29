# shellcheck shell=bash
# A private multi-node Slurm cluster on this machine, for tests (sourced, not run).
#
#   source tests/slurm/multinode.sh
#   mn_up                 # network namespaces + veth network, munged, slurmctld, one slurmd per
#                         # node; waits until every node is idle; traps EXIT/INT/TERM to tear down
#   mn_kill_node NODE     # the node dies: its slurmd SIGKILLed, its link cut, its jobs' processes
#                         # killed
#   mn_job_nodes JOB      # "<task> <state> <node list> <restarts>" per array task, from scontrol
#   mn_down               # also run by the trap; safe to call twice
#
# The layout (prefix $MN_PREFIX, default gsl):
#
#   netns gsl-sw    the switch: bridge gsl-br, one port per host (no address, no other link)
#   netns gsl-ctl   10.77.0.1   slurmctld (host name gsl-ctl); also the login node: sbatch, squeue,
#                               scontrol, scancel of the test run there (wrappers on PATH)
#   netns gsl-n1    10.77.0.11  slurmd -N gsl-n1 (host name gsl-n1)
#   netns gsl-n2    10.77.0.12  slurmd -N gsl-n2
#   netns gsl-n3    10.77.0.13  slurmd -N gsl-n3
#
# Each host is its own network stack joined only to the switch by a veth pair, so every daemon
# uses the default ports and Slurm talks over the private network. No device of the cluster is in
# the machine's own namespace, and nothing routes out of it. Each daemon also runs in its own UTS
# namespace with the host's name, so a job's `hostname` and the runner's temporary names
# (<host>-<pid>) are the node's, as on real machines.
#
# What the hosts share is the file system, as a cluster shares its cluster file system: the
# study's output folder, the config, the spool and log folders (per node by %n in slurm.conf),
# and munge. One munged serves every host through its socket, a file in the shared folder; on a
# real cluster each node runs its own munged, all with the same key. munged has no network side.
#
# Node loss needs the controller to notice and requeue: SlurmdTimeout (here 10 s), JobRequeue=1
# and jobs submitted with --requeue (study.sbatch sets it). Which node ran what is read from
# Slurm's own records: scontrol (NodeList, Restarts) and the job completion log
# (JobCompType=jobcomp/filetxt, one line per ended or requeued run with its NodeList).
# Needs root (namespaces, slurmd), iproute2 (ip) and util-linux (unshare, nsenter).

# shellcheck source=tests/slurm/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

MN_PREFIX=${MN_PREFIX:-gsl}
MN_NODE_COUNT=${MN_NODE_COUNT:-3}
MN_NET=${MN_NET:-10.77.0}
MN_SLURMD_TIMEOUT_S=${MN_SLURMD_TIMEOUT_S:-10}
MN_CTL=$MN_PREFIX-ctl
MN_SWITCH=$MN_PREFIX-sw
MN_NODES=()
for _mn_i in $(seq 1 "$MN_NODE_COUNT"); do MN_NODES+=("$MN_PREFIX-n$_mn_i"); done
unset _mn_i
declare -A MN_PID_SLURMD=()

# The namespaces this harness makes, also those a crashed earlier run left.
_mn_namespaces() {
  ip netns list 2>/dev/null | awk '{print $1}' | grep -E "^${MN_PREFIX}-(ctl|sw|n[0-9]+)\$" || true
}

# Kills every process in network namespace $1 (TERM, then KILL): only this harness's daemons and
# their jobs live there.
_mn_kill_netns() {
  local ns=$1 pids
  pids=$(ip netns pids "$ns" 2>/dev/null | tr '\n' ' ')
  [ -n "${pids// /}" ] || return 0
  # shellcheck disable=SC2086
  kill -TERM $pids 2>/dev/null || true
  for _ in $(seq 1 25); do
    [ -z "$(ip netns pids "$ns" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  pids=$(ip netns pids "$ns" 2>/dev/null | tr '\n' ' ')
  # shellcheck disable=SC2086
  [ -z "${pids// /}" ] || kill -KILL $pids 2>/dev/null || true
  sleep 0.2
}

# Stops whatever runs in the namespaces and deletes them (the switch takes the veth pairs and the
# bridge with it).
_mn_remove_namespaces() {
  local ns
  for ns in $(_mn_namespaces); do _mn_kill_netns "$ns"; done
  for ns in $(_mn_namespaces); do ip netns del "$ns" 2>/dev/null || true; done
}

# The private network: a bridge in the switch namespace, one veth pair per host (host end "eth0"
# in the host's namespace, switch end "<host>" on the bridge), loopback up everywhere.
_mn_make_network() {
  local ns addr i=0
  ip netns add "$MN_SWITCH"
  ip -n "$MN_SWITCH" link set lo up
  ip -n "$MN_SWITCH" link add "$MN_PREFIX-br" type bridge
  ip -n "$MN_SWITCH" link set "$MN_PREFIX-br" up
  for ns in "$MN_CTL" "${MN_NODES[@]}"; do
    if [ "$ns" = "$MN_CTL" ]; then addr=$MN_NET.1; else i=$((i + 1)); addr=$MN_NET.$((10 + i)); fi
    ip netns add "$ns"
    ip -n "$ns" link set lo up
    ip link add eth0 netns "$ns" type veth peer name "$ns" netns "$MN_SWITCH"
    ip -n "$MN_SWITCH" link set "$ns" master "$MN_PREFIX-br" up
    ip -n "$ns" addr add "$addr/24" dev eth0
    ip -n "$ns" link set eth0 up
  done
}

# The address of host $1 (gsl-ctl or gsl-nK).
mn_addr() {
  case $1 in
    "$MN_CTL") echo "$MN_NET.1" ;;
    *) echo "$MN_NET.$((10 + ${1##*-n}))" ;;
  esac
}

# Wrappers that run the Slurm clients on the login node (the controller's namespace), first on
# PATH: the shipped scripts (submit.sh) and lib.sh's squeue polling use them unchanged.
_mn_client_wrappers() {
  local b=$SLURM_HARNESS_DIR/bin c
  mkdir -p "$b"
  for c in sbatch squeue scontrol scancel sinfo; do
    printf '#!/bin/sh\n# the login node of the test cluster is its controller namespace\nexec nsenter --net=/run/netns/%s %s "$@"\n' \
      "$MN_CTL" "$(command -v "$c")" >"$b/$c"
    chmod 0755 "$b/$c"
  done
  export PATH="$b:$PATH"
}

mn_write_conf() {
  local d=$SLURM_HARNESS_DIR
  mkdir -p "$d/state" "$d/log" "$d/run"
  local n
  for n in "${MN_NODES[@]}"; do mkdir -p "$d/spool/$n"; done
  local nodes="$MN_PREFIX-n[1-$MN_NODE_COUNT]" addrs="$MN_NET.1[1-$MN_NODE_COUNT]"
  [ "$MN_NODE_COUNT" -le 9 ] || _mn_die_conf
  cat >"$d/slurm.conf" <<EOF
# Multi-node test cluster written by tests/slurm/multinode.sh: a controller and
# $MN_NODE_COUNT compute nodes, each in its own network namespace on $MN_NET.0/24.
ClusterName=glidermn
SlurmctldHost=$MN_CTL($MN_NET.1)
$(_slurm_conf_common "$d")
# Slurm's own record of every run of every job, with its NodeList (there is no slurmdbd here).
JobCompType=jobcomp/filetxt
JobCompLoc=$d/log/jobcomp.txt
# A node that stops answering is DOWN after SlurmdTimeout s (default 300); its batch jobs that
# allow it (sbatch --requeue, or JobRequeue=1 for all) go back to the queue and run elsewhere.
SlurmdTimeout=$MN_SLURMD_TIMEOUT_S
JobRequeue=1
MessageTimeout=5
# A node DOWN for not responding comes back by itself when its slurmd registers again.
ReturnToService=2
DependencyParameters=kill_invalid_depend
# The node's CPUs are what this file says (the hosts share one machine's cores).
SlurmdParameters=config_overrides
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool/%n
SlurmctldPidFile=$d/run/slurmctld.pid
SlurmdPidFile=$d/run/slurmd-%n.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd-%n.log
NodeName=$nodes NodeAddr=$addrs CPUs=1 State=UNKNOWN
PartitionName=test Nodes=$nodes Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$d/slurm.conf
}
_mn_die_conf() { _slurm_die "MN_NODE_COUNT must be 1..9"; }

# Runs "$@" in network namespace $1 with host name $1 (a UTS namespace of its own), in the
# background, output to $2; the pid is the daemon's own (unshare, sh and nsenter all exec).
# nsenter, not `ip netns exec`: that also remounts /sys in a mount namespace of its own, which
# hides /sys/fs/cgroup from slurmd; only the network stack is the host's own.
_mn_spawn() {
  local ns=$1 log=$2; shift 2
  # shellcheck disable=SC2016 # expanded by the inner shell
  unshare --uts sh -c 'hostname "$0" && exec nsenter --net=/run/netns/"$0" "$@"' "$ns" "$@" >"$log" 2>&1 &
  disown $!  # stopped by pid (or with its namespace); no job notices when one is killed
}

mn_start_slurmd() {
  local node=$1
  _mn_spawn "$node" "$SLURM_HARNESS_DIR/log/slurmd-$node.out" slurmd -D -f "$SLURM_CONF" -N "$node"
  MN_PID_SLURMD[$node]=$!
}

# The state of every node: "<node> <state>" lines.
mn_node_states() { sinfo -h -N -o '%N %T' 2>/dev/null | sort -u; }

# Waits until each given node is in state $1 (e.g. idle, down*): up to $2 s.
mn_wait_nodes() {
  local want=$1 timeout=$2; shift 2
  local deadline=$(( $(date +%s) + timeout )) n ok states
  while :; do
    states=$(mn_node_states)
    ok=1
    for n in "$@"; do grep -qE "^$n ${want//\*/\\*}\$" <<<"$states" || ok=0; done
    [ "$ok" = 1 ] && return 0
    if [ "$(date +%s)" -ge "$deadline" ]; then
      printf '%s\n' "$states" >&2
      _slurm_die "nodes $* not $want after $timeout s"
      return 1
    fi
    sleep 0.5
  done
}

mn_up() {
  [ "$(id -u)" = 0 ] || _slurm_die "a multi-node test cluster needs root (uid is $(id -u))" || return 1
  command -v ip >/dev/null && command -v unshare >/dev/null && command -v nsenter >/dev/null \
    || _slurm_die "needs ip (iproute2), unshare and nsenter (util-linux)" || return 1
  SLURM_HARNESS_DIR=${SLURM_HARNESS_DIR:-$(mktemp -d /tmp/glider-slurm-mn.XXXXXX)}
  mkdir -p "$SLURM_HARNESS_DIR"
  chmod 0755 "$SLURM_HARNESS_DIR"  # munged wants its socket's folders searchable by all
  trap mn_down EXIT
  trap 'exit 130' INT
  trap 'exit 143' TERM
  slurm_install || return 1
  local t0; t0=$(_slurm_now_ms)
  local left; left=$(_mn_namespaces | tr '\n' ' ')
  if [ -n "${left// /}" ]; then
    _slurm_log "removing namespaces a previous run left: $left"
    _mn_remove_namespaces
  fi
  _mn_make_network
  mn_write_conf
  _mn_client_wrappers
  _slurm_start_munged || return 1
  _mn_spawn "$MN_CTL" "$SLURM_HARNESS_DIR/log/slurmctld.out" slurmctld -D -f "$SLURM_CONF"
  MN_PID_CTLD=$!
  local n
  for n in "${MN_NODES[@]}"; do mn_start_slurmd "$n"; done
  mn_wait_nodes idle "$SLURM_READY_TIMEOUT_S" "${MN_NODES[@]}" || { mn_dump_logs; return 1; }
  MN_STARTUP_MS=$(( $(_slurm_now_ms) - t0 ))
  _slurm_log "cluster up in ${MN_STARTUP_MS} ms: slurmctld on $MN_CTL ($(mn_addr "$MN_CTL"));" \
    "$(for n in "${MN_NODES[@]}"; do printf '%s (%s) ' "$n" "$(mn_addr "$n")"; done)idle; dir $SLURM_HARNESS_DIR"
  _slurm_log "nodes: $(mn_node_states | tr '\n' ';')"
}

# Node $1 dies: its slurmd is SIGKILLed, its link is cut (the switch port goes away) and what is
# left of its jobs (slurmstepd, the job's processes: slurmstepd outlives slurmd) is SIGKILLed
# too, as a lost machine stops writing to the shared file system.
mn_kill_node() {
  local node=$1 pids
  kill -KILL "${MN_PID_SLURMD[$node]}" 2>/dev/null || true
  ip -n "$MN_SWITCH" link del "$node"
  pids=$(ip netns pids "$node" | tr '\n' ' ')
  # shellcheck disable=SC2086
  [ -z "${pids// /}" ] || kill -KILL $pids 2>/dev/null || true
  _slurm_log "node $node killed: slurmd (pid ${MN_PID_SLURMD[$node]}) and job processes (${pids:-none}) SIGKILLed, link cut"
}

# "<task id> <state> <node list> restarts=<n>" for each task of array job $1, from scontrol.
mn_job_nodes() {
  scontrol -o show job "$1" 2>/dev/null | awk '{
    id = ""; st = ""; nl = ""; rs = ""
    for (i = 1; i <= NF; i++) {
      if ($i ~ /^JobId=/) jid = substr($i, 7)
      if ($i ~ /^ArrayJobId=/) a = substr($i, 12)
      if ($i ~ /^ArrayTaskId=/) t = substr($i, 13)
      if ($i ~ /^JobState=/) st = substr($i, 10)
      if ($i ~ /^NodeList=/) nl = substr($i, 10)
      if ($i ~ /^Restarts=/) rs = substr($i, 10)
    }
    print a "_" t, st, nl, "restarts=" rs
  }' | sort -t_ -k2 -n
}

# The job completion log's lines of every task of array job $1 (each task has a job id of its
# own): "JobId=.. JobState=.. NodeList=..", one per run of a task.
mn_jobcomp() {
  local f=$SLURM_HARNESS_DIR/log/jobcomp.txt id
  [ -f "$f" ] || return 0
  for id in $(scontrol -o show job "$1" | sed -n 's/^JobId=\([0-9]*\) .*/\1/p'); do
    grep -E "^JobId=$id " "$f" | sed -E 's/.*(JobId=[0-9]+).*(JobState=[A-Z_]+).*(NodeList=[^ ]+).*/\1 \2 \3/'
  done
}

mn_dump_logs() {
  local f
  for f in "$SLURM_HARNESS_DIR"/log/*.log "$SLURM_HARNESS_DIR"/log/*.out "$SLURM_HARNESS_DIR"/munge/munged.log; do
    [ -f "$f" ] || continue
    printf -- '--- %s (last 20 lines) ---\n' "$f" >&2
    tail -n 20 "$f" >&2
  done
}

# Cancels every job, stops every process in the namespaces, deletes the namespaces, stops
# munged, removes the temp dir (unless SLURM_KEEP_DIR=1).
mn_down() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -n "${MN_PID_CTLD:-}" ] && kill -0 "$MN_PID_CTLD" 2>/dev/null; then
    local jobs
    jobs=$(squeue -h -o '%F' 2>/dev/null | sort -u | tr '\n' ' ')
    # shellcheck disable=SC2086
    [ -z "${jobs// /}" ] || { _slurm_log "cancelling jobs still queued or running: $jobs"; scancel $jobs 2>/dev/null || true; }
  fi
  [ "$rc" = 0 ] || mn_dump_logs
  _mn_remove_namespaces
  _slurm_stop_pid munged "${SLURM_PID_MUNGED:-}"
  SLURM_PID_MUNGED='' MN_PID_CTLD=''
  [ -n "$(_mn_namespaces)" ] && _slurm_log "warning: namespaces left: $(_mn_namespaces | tr '\n' ' ')"
  if [ -n "${SLURM_HARNESS_DIR:-}" ] && [ "${SLURM_KEEP_DIR:-0}" != 1 ]; then
    rm -rf "$SLURM_HARNESS_DIR"
  fi
  _slurm_log "multi-node cluster torn down"
  return "$rc"
}

# ==== The runner on the cluster =================================================================
# Uses tests/slurm/runner-study.sh's checks (_slurm_mcaps_whole, _slurm_same_case_files).
# shellcheck source=tests/slurm/runner-study.sh
source "$(dirname "${BASH_SOURCE[0]}")/runner-study.sh"

# The case ids of shard $3 of $2 of scenario $4 (runner $1), one a line: k mod N = i.
_mn_shard_ids() {
  local runner=$1 n=$2 i=$3 scenario=$4 k=0 id
  while IFS= read -r id; do
    [ $((k % n)) = "$i" ] && echo "$id"
    k=$((k + 1))
  done < <("$runner" plan "$scenario" --json | sed -n 's/.*"id":"\([^"]*\)".*/\1/p')
}

# Every case of DIR is there exactly once, whole, with no temporary or lock file left beside it:
# one <id>.mcap, <id>.log, cases/<id>.json per plan case (and no other), every MCAP file read to
# its end, timing.csv with one row per case; summary.csv and every case file byte for byte REF's.
_mn_study_whole() {
  local runner=$1 scenario=$2 ref=$3 dir=$4 what=$5 ids left
  ids=$("$runner" plan "$scenario" --json | sed -n 's/.*"id":"\([^"]*\)".*/\1/p' | sort)
  cmp "$ref/summary.csv" "$dir/summary.csv" \
    || { diff "$ref/summary.csv" "$dir/summary.csv" | head -n 20 >&2 || true
         _slurm_die "$what: merged summary.csv differs from the single-machine run"; return 1; }
  [ "$(cd "$dir" && find . -maxdepth 1 -name '*.mcap' | sed 's|^\./||; s|\.mcap$||' | sort)" = "$ids" ] \
    || { _slurm_die "$what: the MCAP files are not one per case"; return 1; }
  [ "$(cd "$dir/cases" && find . -maxdepth 1 -name '*.json' | sed 's|^\./||; s|\.json$||' | sort)" = "$ids" ] \
    || { _slurm_die "$what: the case records are not one per case"; return 1; }
  [ "$(tail -n +2 "$dir/timing.csv" | cut -d, -f1 | sort)" = "$ids" ] \
    || { _slurm_die "$what: timing.csv does not list every case once"; return 1; }
  _slurm_same_case_files "$ref" "$dir" || return 1
  _slurm_mcaps_whole "$dir" || { _slurm_die "$what: a partial MCAP file"; return 1; }
  left=$(find "$dir" -name '*.tmp-*' -o -name '.owner-*' -o -name '.claim-*')
  [ -z "$left" ] || { _slurm_die "$what: temporary or lock files left: $left"; return 1; }
}

# Waits until a task of array job $1 runs on some node with at least one of its cases complete
# and at least one not; prints "<task> <node>". Up to 120 s.
_mn_catch_mid_shard() {
  local array=$1 runner=$2 scenario=$3 n=$4 out=$5
  local deadline=$(( $(date +%s) + 120 )) line task node done_n all id
  while [ "$(date +%s)" -lt "$deadline" ]; do
    while read -r line; do
      read -r task node <<<"$line"
      [ -n "$node" ] || continue
      done_n=0 all=0
      for id in $(_mn_shard_ids "$runner" "$n" "${task##*_}" "$scenario"); do
        all=$((all + 1))
        [ -e "$out/cases/$id.json" ] && done_n=$((done_n + 1))
      done
      if [ "$done_n" -ge 1 ] && [ "$done_n" -lt "$all" ]; then
        echo "$task $node $done_n $all"
        return 0
      fi
    done < <(squeue -h -r -t running -j "$array" -o '%i %N' 2>/dev/null)
    sleep 0.1
  done
  _slurm_die "no task of array $array could be caught between cases"
}

#   mn_runner_study RUNNER SCENARIO
#
# 1. single-machine reference: RUNNER run SCENARIO --out REF
# 2. scripts/slurm/submit.sh -n 4 -c 1 on the 3 nodes: which node ran each task (scontrol, the
#    job completion log); at least two nodes; the merged summary.csv cmp REF's
# 3. again, and a node is killed while its task is between cases: the controller marks it down,
#    requeues its task(s), they complete on the other nodes (skipping the cases the dead run
#    finished), the afterok merge runs; summary.csv cmp REF's, every case once and whole.
mn_runner_study() {
  local runner=${1:?runner binary} scenario=${2:?scenario yaml}
  local root; root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
  local submit="$root/scripts/slurm/submit.sh" py=${GLIDER_PYTHON:-python3}
  runner=$(realpath -- "$runner")
  scenario=$(realpath -- "$scenario")
  "$py" -c 'import mcap.reader' 2>/dev/null \
    || { _slurm_die "$py cannot import mcap (set GLIDER_PYTHON to target/venv/bin/python, made by 00-python-env.sh)"; return 1; }
  local work; work=$(mktemp -d "$SLURM_HARNESS_DIR/study.XXXXXX")
  # shellcheck disable=SC2034 # the study's folder, for later checks of the stage (its ref/)
  MN_WORK=$work
  local t0 ids array merge nodes line
  t0=$(_slurm_now_ms)
  "$runner" run "$scenario" --out "$work/ref" --threads 2 >"$work/ref.log" 2>&1 \
    || { tail -n 20 "$work/ref.log" >&2; _slurm_die "single-machine run of $scenario failed"; return 1; }
  _slurm_log "single machine: $(( $(wc -l <"$work/ref/summary.csv") - 1 )) cases in $(( $(_slurm_now_ms) - t0 )) ms"

  # 2. Across the nodes.
  t0=$(_slurm_now_ms)
  ids=$(FMU_RUNNER=$runner "$submit" -n 4 -c 1 --logs "$work/logs" "$scenario" "$work/spread") || return 1
  read -r array merge <<<"$ids"
  slurm_wait_study "$array" "$merge" "$work/logs" || return 1
  _slurm_log "study on 3 nodes: array $array + merge $merge in $(( $(_slurm_now_ms) - t0 )) ms; where each shard ran (scontrol):"
  mn_job_nodes "$array" | sed 's/^/[slurm]   /' >&2
  nodes=$(mn_job_nodes "$array" | awk '{print $3}' | sort -u)
  [ "$(wc -l <<<"$nodes")" -ge 2 ] || { _slurm_die "every shard ran on $nodes: not spread over nodes"; return 1; }
  _slurm_log "the job completion log says the same:"
  mn_jobcomp "$array" | sed 's/^/[slurm]   /' >&2
  _mn_study_whole "$runner" "$scenario" "$work/ref" "$work/spread" "study on 3 nodes" || return 1
  _slurm_log "study on 3 nodes: shards ran on $(tr '\n' ' ' <<<"$nodes"); summary.csv byte for byte the single-machine one"

  # 3. A node lost mid-study.
  t0=$(_slurm_now_ms)
  ids=$(FMU_RUNNER=$runner "$submit" -n 4 -c 1 --logs "$work/logs" "$scenario" "$work/lost") || return 1
  read -r array merge <<<"$ids"
  local caught task node done_n all t_kill
  caught=$(_mn_catch_mid_shard "$array" "$runner" "$scenario" 4 "$work/lost") || return 1
  read -r task node done_n all <<<"$caught"
  local victims; victims=$(squeue -h -r -t running -j "$array" -o '%i %N' | awk -v n="$node" '$2 == n {print $1}' | tr '\n' ' ')
  _slurm_log "node loss: $node runs task(s) $victims; task $task has $done_n of its $all cases complete"
  mn_kill_node "$node"
  t_kill=$(_slurm_now_ms)
  mn_wait_nodes 'down*' $(( MN_SLURMD_TIMEOUT_S * 6 )) "$node" || return 1
  _slurm_log "node loss: the controller marked $node down $(( $(_slurm_now_ms) - t_kill )) ms after the kill: $(mn_node_states | tr '\n' ';')"
  _slurm_log "node loss: tasks now: $(mn_job_nodes "$array" | tr '\n' ';')"
  # Slurm holds a requeued batch job for about two minutes (Reason=BeginTime, EligibleTime =
  # requeue + ~120 s). An operator may release it at once, as here, to keep the test short.
  local pend
  for pend in $(squeue -h -r -t pending -j "$array" -o '%i'); do
    local info eligible
    info=$(scontrol -o show job "$pend")
    eligible=$(grep -oE 'EligibleTime=[^ ]+' <<<"$info" | cut -d= -f2)
    _slurm_log "node loss: $pend requeued: $(grep -oE '(JobState|Restarts|EligibleTime)=[^ ]+' <<<"$info" | tr '\n' ' ')" \
      "(eligible in $(( $(date -d "$eligible" +%s) - $(date +%s) )) s)"
    scontrol update JobId="$pend" StartTime=now
    _slurm_log "node loss: $pend released (scontrol update JobId=$pend StartTime=now)"
  done
  slurm_wait_study "$array" "$merge" "$work/logs" || return 1
  _slurm_log "node loss: every task completed; where each ran in the end (scontrol):"
  mn_job_nodes "$array" | sed 's/^/[slurm]   /' >&2
  _slurm_log "node loss: the job completion log, every run of every task:"
  mn_jobcomp "$array" | sed 's/^/[slurm]   /' >&2
  local requeued; requeued=$(mn_job_nodes "$array" | awk '$4 != "restarts=0" {print $1}')
  [ -n "$requeued" ] || { _slurm_die "no task was requeued after $node died"; return 1; }
  for line in $requeued; do
    if mn_job_nodes "$array" | awk -v t="$line" '$1 == t {print $3}' | grep -qx "$node"; then
      _slurm_die "task $line ran again on the dead node $node"; return 1
    fi
  done
  local tlog="$work/logs/glider-study-${task}.log"
  grep -E '^glider-study:|already complete' "$tlog" | sed 's/^/[slurm]   /' >&2
  grep -q "$done_n of $all case(s) already complete" "$tlog" \
    || { cat "$tlog" >&2; _slurm_die "the rerun of task $task did not skip the $done_n cases its dead run finished"; return 1; }
  _mn_study_whole "$runner" "$scenario" "$work/ref" "$work/lost" "study with $node lost" || return 1
  _slurm_log "node loss: $node killed mid-study, task(s) $(tr '\n' ' ' <<<"$requeued")requeued and completed elsewhere, merge ran;" \
    "summary.csv byte for byte the single-machine one, each case once and whole, in $(( $(_slurm_now_ms) - t0 )) ms"
}
