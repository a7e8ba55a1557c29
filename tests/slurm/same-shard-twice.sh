# shellcheck shell=bash
# The same shard twice at once into one folder (sourced; used by the Slurm campaign, scripts/campaign.d/slurm.sh).
#
#   same_shard_twice RUNNER SCENARIO REF_DIR
#
# On a cluster a shard can run twice at the same time: Slurm requeues the task of a node it
# declared dead while that node, only stalled or cut off, still runs it; a Kubernetes index is
# retried while its first pod is still terminating. Both runs write the same cases into the shared
# folder. Here two `RUNNER run SCENARIO --out DIR --shard 1/4` processes share a folder that holds
# every other shard's cases (copied from REF_DIR, a finished single-machine run), in several
# interleavings:
#   together            both started at once
#   offset              the second 0.15 s after the first (within its first case)
#   after-first-case    the second once the first has finished a case (it skips that one)
#   stalled             the first is stopped (SIGSTOP) mid-shard, the second runs the whole shard,
#                       then the first resumes and finishes: a stalled node that comes back (the
#                       second waits about 10 s for the case the stopped one has claimed, then
#                       runs it too; the first, resumed, keeps the second's rows of the rest)
#   pid-1               each in its own PID and UTS namespace (two containers, host names
#                       gsl-pod-a and gsl-pod-b), so both runners are pid 1
# Each case is claimed while it runs (.claim-<id>.lock), so the two runs share the shard's cases
# rather than both computing each. After each: both runs exit 0; every case is there once and whole (one MCAP, log and record,
# the MCAP read to its end, byte for byte REF's), no temporary or lock file is left, and
# `RUNNER merge` writes REF's summary.csv byte for byte. SAME_SHARD_TRIALS="stalled pid-1" runs
# only those.
# Needs root for the pid-1 interleaving (unshare); tests/slurm/lib.sh and multinode.sh loaded.

# A trial folder: REF_DIR without shard 1's case files and without the tables.
_sst_folder() {
  local ref=$1 dir=$2 id; shift 2
  cp -a "$ref" "$dir"
  rm -f "$dir/summary.csv" "$dir/timing.csv"
  for id in "$@"; do rm -f "$dir/$id.mcap" "$dir/$id.log" "$dir/cases/$id.json"; done
}

same_shard_twice() {
  local runner=${1:?runner binary} scenario=${2:?scenario yaml} ref=${3:?reference folder}
  runner=$(realpath -- "$runner")
  scenario=$(realpath -- "$scenario")
  local work; work=$(mktemp -d "$SLURM_HARNESS_DIR/twice.XXXXXX")
  local ids; mapfile -t ids < <(_mn_shard_ids "$runner" 4 1 "$scenario")
  local trial dir pa pb ra rb t0 args=(run "$scenario" --shard 1/4 --threads 1)
  local trials
  read -r -a trials <<<"${SAME_SHARD_TRIALS:-together offset after-first-case stalled pid-1}"
  for trial in "${trials[@]}"; do
    dir=$work/$trial
    _sst_folder "$ref" "$dir" "${ids[@]}"
    t0=$(_slurm_now_ms)
    case $trial in
      pid-1)
        # shellcheck disable=SC2016 # expanded by the inner shell
        unshare --pid --fork --uts sh -c 'hostname "$0" && exec "$@"' gsl-pod-a "$runner" "${args[@]}" --out "$dir" >"$dir.a.log" 2>&1 &
        pa=$!
        # shellcheck disable=SC2016
        unshare --pid --fork --uts sh -c 'hostname "$0" && exec "$@"' gsl-pod-b "$runner" "${args[@]}" --out "$dir" >"$dir.b.log" 2>&1 &
        pb=$!
        ;;
      *)
        "$runner" "${args[@]}" --out "$dir" >"$dir.a.log" 2>&1 &
        pa=$!
        case $trial in
          offset) sleep 0.15 ;;
          after-first-case|stalled)
            while ! [ -e "$dir/cases/${ids[0]}.json" ]; do
              kill -0 "$pa" 2>/dev/null || break
              sleep 0.02
            done
            ;;
        esac
        if [ "$trial" = stalled ]; then
          kill -STOP "$pa"
          "$runner" "${args[@]}" --out "$dir" >"$dir.b.log" 2>&1 || { kill -CONT "$pa"; wait "$pa" || true; cat "$dir.b.log" >&2
            _slurm_die "same shard twice ($trial): the second run failed"; return 1; }
          pb=
          kill -CONT "$pa"
        else
          "$runner" "${args[@]}" --out "$dir" >"$dir.b.log" 2>&1 &
          pb=$!
        fi
        ;;
    esac
    ra=0 rb=0
    wait "$pa" || ra=$?
    [ -z "$pb" ] || wait "$pb" || rb=$?
    if [ "$ra" != 0 ] || [ "$rb" != 0 ]; then
      cat "$dir.a.log" "$dir.b.log" >&2
      _slurm_die "same shard twice ($trial): exit codes $ra and $rb"
      return 1
    fi
    "$runner" merge "$scenario" --out "$dir" >"$dir.merge.log" 2>&1 \
      || { cat "$dir.merge.log" >&2; _slurm_die "same shard twice ($trial): merge failed"; return 1; }
    _mn_study_whole "$runner" "$scenario" "$ref" "$dir" "same shard twice ($trial)" || return 1
    _slurm_log "same shard twice ($trial): both runs of shard 1/4 exit 0 in $(( $(_slurm_now_ms) - t0 )) ms;" \
      "first: $(grep -c ' passed in ' "$dir.a.log") case(s) run, second: $(grep -c ' passed in ' "$dir.b.log");" \
      "each case once and whole; merged summary.csv byte for byte the single-machine one"
  done
}
