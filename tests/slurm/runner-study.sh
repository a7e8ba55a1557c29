# shellcheck shell=bash
# The real runner on the private Slurm cluster, sourced by scripts/test.d/25-slurm.sh
# after slurm_up. It uses exactly the interface of scripts/slurm/ (run SCENARIO --out DIR --shard
# auto --shard-count N; merge SCENARIO --out DIR) and the runner's folder layout: per case
# <id>.mcap, <id>.log, cases/<id>.json; per shard timing-<i>of<N>.csv; plan.json; and, written
# only by a whole run or by merge, summary.csv and timing.csv.
#
#   slurm_runner_shards_check RUNNER SCENARIO   (--shard auto: the case files of one machine)
#   slurm_runner_study RUNNER SCENARIO          (array + afterok merge == one machine; kill, rerun)

# Every MCAP file under DIR is whole: the python mcap reader reads its summary and every message.
_slurm_mcaps_whole() {
  local dir=$1 py=${GLIDER_PYTHON:-python3} f bad=0
  while IFS= read -r -d '' f; do
    "$py" - "$f" <<'PY' || { echo "partial or unreadable MCAP: $f" >&2; bad=1; }
import sys
from mcap.reader import make_reader
with open(sys.argv[1], "rb") as fh:
    reader = make_reader(fh)
    reader.get_summary()
    for _ in reader.iter_messages():
        pass
PY
  done < <(find "$dir" -name '*.mcap' -print0)
  [ "$bad" = 0 ]
}

# The case files (MCAP and log) under A and B are the same set, byte for byte.
_slurm_same_case_files() {
  local a=$1 b=$2 la lb f
  la=$(cd "$a" && find . -maxdepth 1 \( -name '*.mcap' -o -name '*.log' \) | sort)
  lb=$(cd "$b" && find . -maxdepth 1 \( -name '*.mcap' -o -name '*.log' \) | sort)
  [ -n "$la" ] || { _slurm_die "$a holds no case file"; return 1; }
  [ "$la" = "$lb" ] || { diff <(echo "$la") <(echo "$lb") >&2 || true; _slurm_die "$a and $b hold other case files"; return 1; }
  for f in $la; do
    cmp "$a/$f" "$b/$f" || { _slurm_die "case file $f differs between $a and $b"; return 1; }
  done
}

#   slurm_runner_shards_check RUNNER SCENARIO
#
# A single-machine run and a 4-task array (submit.sh --no-merge) of the same scenario write the
# same set of case MCAP files, each byte for byte the same; every array task completes.
slurm_runner_shards_check() {
  local runner=${1:?runner binary} scenario=${2:?scenario yaml}
  local root; root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
  runner=$(realpath -- "$runner")
  scenario=$(realpath -- "$scenario")
  local work; work=$(mktemp -d "$SLURM_HARNESS_DIR/shards.XXXXXX")
  local ids array merge
  "$runner" run "$scenario" --out "$work/ref" >"$work/ref.log" 2>&1 \
    || { tail -n 20 "$work/ref.log" >&2; _slurm_die "single-machine run of $scenario failed"; return 1; }
  ids=$(FMU_RUNNER=$runner "$root/scripts/slurm/submit.sh" -n 4 -c 1 --no-merge --logs "$work/logs" \
    "$scenario" "$work/slurm") || return 1
  read -r array merge <<<"$ids"
  slurm_wait "$array"
  slurm_expect_completed "$array" || { tail -n 20 "$work"/logs/* >&2; return 1; }
  local ref_list slurm_list f n=0
  ref_list=$(cd "$work/ref" && find . -name '*.mcap' | sort)
  slurm_list=$(cd "$work/slurm" && find . -name '*.mcap' | sort)
  [ -n "$ref_list" ] || { _slurm_die "the single-machine run wrote no MCAP file"; return 1; }
  if [ "$ref_list" != "$slurm_list" ]; then
    diff <(echo "$ref_list") <(echo "$slurm_list") >&2 || true
    _slurm_die "the 4 shards wrote other case files than the single-machine run"
    return 1
  fi
  for f in $ref_list; do
    cmp "$work/ref/$f" "$work/slurm/$f" || { _slurm_die "case log $f differs between the runs"; return 1; }
    n=$((n + 1))
  done
  _slurm_log "runner --shard auto on Slurm: 4 tasks wrote the $n case MCAP files of the single-machine run, byte for byte"
}

#   slurm_runner_study RUNNER SCENARIO
#
# 1. single-machine reference: RUNNER run SCENARIO --out REF            -> REF/summary.csv
# 2. scripts/slurm/submit.sh -n 4: array of 4 + afterok merge           -> OUT/summary.csv, cmp REF;
#    the shards wrote their own timing-<i>of4.csv, the merge timing.csv
# 3. a second submission with --no-merge; task 1 is killed (SIGKILL, scancel --full) once its first
#    case file exists: every MCAP file in the folder is whole (the python mcap reader, via
#    $GLIDER_PYTHON, reads it to the end), no shard wrote summary.csv, and `merge` exits 1, names
#    exactly shard 1's unfinished cases and writes nothing; `submit.sh --only 1` reruns shard 1
#    (skipping its finished cases) with the merge as afterok -> summary.csv cmp REF, and every case
#    file byte for byte REF's.
# SCENARIO must give shard 1 of 4 several cases that take a while each (tests/slurm/day-study.yaml);
# the test fails, not passes, if shard 1 could not be caught mid-run.
slurm_runner_study() {
  local runner=${1:?runner binary} scenario=${2:?scenario yaml}
  local root; root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
  local submit="$root/scripts/slurm/submit.sh"
  local py=${GLIDER_PYTHON:-python3}
  runner=$(realpath -- "$runner")
  scenario=$(realpath -- "$scenario")
  local work; work=$(mktemp -d "$SLURM_HARNESS_DIR/study.XXXXXX")
  local t0 ids array merge state="" have=0 id k=0 shard1=() i
  "$py" -c 'import mcap.reader' 2>/dev/null \
    || { _slurm_die "$py cannot import mcap (set GLIDER_PYTHON to target/venv/bin/python, made by 00-python-env.sh)"; return 1; }

  # 1. One machine.
  t0=$(_slurm_now_ms)
  "$runner" run "$scenario" --out "$work/ref" >"$work/ref.log" 2>&1 \
    || { tail -n 20 "$work/ref.log" >&2; _slurm_die "single-machine run of $scenario failed"; return 1; }
  [ -s "$work/ref/summary.csv" ] || { _slurm_die "single-machine run wrote no summary.csv"; return 1; }
  _slurm_log "runner study: single-machine run in $(( $(_slurm_now_ms) - t0 )) ms"
  # Shard 1's case ids, from the plan (k mod 4 = 1).
  while IFS= read -r id; do
    [ $((k % 4)) = 1 ] && shard1+=("$id")
    k=$((k + 1))
  done < <("$runner" plan "$scenario" --json | sed -n 's/.*"id":"\([^"]*\)".*/\1/p')
  [ ${#shard1[@]} -ge 2 ] || { _slurm_die "$scenario gives shard 1/4 fewer than 2 cases"; return 1; }

  # 2. The study as an array of 4 with the merge as an afterok dependency.
  t0=$(_slurm_now_ms)
  ids=$(FMU_RUNNER=$runner "$submit" -n 4 -c 1 --logs "$work/logs" "$scenario" "$work/slurm") || return 1
  read -r array merge <<<"$ids"
  slurm_wait_study "$array" "$merge" "$work/logs" || return 1
  cmp "$work/ref/summary.csv" "$work/slurm/summary.csv" \
    || { diff "$work/ref/summary.csv" "$work/slurm/summary.csv" | head -n 20 >&2 || true
         _slurm_die "merged summary.csv differs from the single-machine run"; return 1; }
  for i in 0 1 2 3; do
    [ -s "$work/slurm/timing-${i}of4.csv" ] || { _slurm_die "shard $i/4 wrote no timing-${i}of4.csv"; return 1; }
  done
  [ -s "$work/slurm/timing.csv" ] || { _slurm_die "the merge wrote no timing.csv"; return 1; }
  cmp "$work/ref/plan.json" "$work/slurm/plan.json" || { _slurm_die "the shards' plan.json differs from one machine's"; return 1; }
  _slurm_same_case_files "$work/ref" "$work/slurm" || return 1
  _slurm_log "runner study: 4 shards + afterok merge in $(( $(_slurm_now_ms) - t0 )) ms; summary.csv byte for byte the single-machine one ($(( $(wc -l <"$work/ref/summary.csv") - 1 )) cases)"

  # 3. Kill shard 1 mid-run; no partial file; merge refuses; rerunning shard 1 completes the study.
  ids=$(FMU_RUNNER=$runner "$submit" -n 4 -c 1 --no-merge --logs "$work/logs" "$scenario" "$work/killed") || return 1
  read -r array merge <<<"$ids"
  local deadline=$(( $(date +%s) + 120 ))
  while [ "$(date +%s)" -lt "$deadline" ]; do
    state=$(slurm_state "${array}_1" | awk '{print $2}')
    have=0
    for id in "${shard1[@]}"; do [ -e "$work/killed/$id.mcap" ] && have=$((have + 1)); done
    [ "$state" = RUNNING ] && [ "$have" -ge 1 ] && break
    case $state in COMPLETED|FAILED|CANCELLED*|TIMEOUT|NODE_FAIL) break ;; esac
    sleep 0.05
  done
  [ "$state" = RUNNING ] && [ "$have" -ge 1 ] \
    || { _slurm_die "shard 1 could not be caught mid-run (state '${state:-none}', $have of ${#shard1[@]} cases done)"; return 1; }
  scancel --signal=KILL --full "${array}_1"
  slurm_wait "$array" || return 1
  state=$(slurm_state "${array}_1" | awk '{print $2}')
  local done_ids=() todo=()
  for id in "${shard1[@]}"; do
    if [ -e "$work/killed/cases/$id.json" ]; then done_ids+=("$id"); else todo+=("$id"); fi
  done
  [ "$state" != COMPLETED ] && [ ${#todo[@]} -ge 1 ] \
    || { _slurm_die "shard 1 finished before it was killed (state $state): make the study longer"; return 1; }
  _slurm_log "runner study: shard 1 killed (state $state) after ${#done_ids[@]} of its ${#shard1[@]} cases"
  _slurm_mcaps_whole "$work/killed" || { _slurm_die "killing shard 1 left a partial MCAP file"; return 1; }
  [ ! -e "$work/killed/summary.csv" ] || { _slurm_die "a shard wrote summary.csv"; return 1; }
  local before after
  before=$(cd "$work/killed" && find . -type f ! -name '*.tmp-*' -exec md5sum {} + | sort)
  if "$runner" merge "$scenario" --out "$work/killed" >"$work/merge-incomplete.log" 2>&1; then
    _slurm_die "merge accepted a study whose shard 1 was killed"; return 1
  fi
  after=$(cd "$work/killed" && find . -type f ! -name '*.tmp-*' -exec md5sum {} + | sort)
  [ "$before" = "$after" ] || { _slurm_die "a failed merge changed the folder"; return 1; }
  local named; named=$(sed -n 's/^missing: //p' "$work/merge-incomplete.log")
  [ "$named" = "$(printf '%s\n' "${todo[@]}")" ] \
    || { cat "$work/merge-incomplete.log" >&2; _slurm_die "merge named other missing cases than shard 1's unfinished ${todo[*]}"; return 1; }
  _slurm_log "runner study: merge refuses the incomplete study and names its ${#todo[@]} missing cases: $(tail -n 1 "$work/merge-incomplete.log")"
  t0=$(_slurm_now_ms)
  ids=$(FMU_RUNNER=$runner "$submit" -n 4 -c 1 --only 1 --logs "$work/logs" "$scenario" "$work/killed") || return 1
  read -r array merge <<<"$ids"
  slurm_wait_study "$array" "$merge" "$work/logs" || return 1
  grep -q "${#done_ids[@]} of ${#shard1[@]} case(s) already complete" "$work/logs/glider-study-${array}_1.log" \
    || [ ${#done_ids[@]} = 0 ] || { cat "$work/logs/glider-study-${array}_1.log" >&2; _slurm_die "the rerun of shard 1 did not skip its ${#done_ids[@]} finished cases"; return 1; }
  cmp "$work/ref/summary.csv" "$work/killed/summary.csv" \
    || { _slurm_die "after rerunning shard 1 the summary differs from the single-machine run"; return 1; }
  _slurm_same_case_files "$work/ref" "$work/killed" || return 1
  local temps; temps=$(find "$work/killed" -name '*.tmp-*')
  [ -z "$temps" ] || { _slurm_die "temporary files left after the rerun: $temps"; return 1; }
  _slurm_log "runner study: submit.sh --only 1 reran ${#todo[@]} case(s) + merge in $(( $(_slurm_now_ms) - t0 )) ms; summary.csv and every case file byte for byte the single-machine run's"
}

