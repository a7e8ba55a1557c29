#!/usr/bin/env bash
# The long campaigns, run apart from the test command (docs/testing.md):
#
#   bash scripts/campaign.sh NAME [ARGS...]   # one campaign: fuzz, mutants, memcheck, studies, slurm, load
#   bash scripts/campaign.sh all              # every campaign with its default arguments, in that order
#   bash scripts/campaign.sh list             # the campaigns and what each covers
#
# A campaign is scripts/campaign.d/NAME.sh. It prints its figures as lines `figure: <text>` (every
# other line goes to its log, target/campaigns/NAME.log). When it ends, one row is appended to the
# campaign's record docs/campaigns/NAME.md: the commit (with `+` if the tree had changes), the date
# (UTC), the duration, the arguments, the result (passed, or failed with the exit status) and the
# figures (a `+` after the commit: the tree had changes other than the records). The records are committed, so the docs can cite what was measured, on which commit.
set -euo pipefail
cd "$(dirname "$0")/.."
ALL=(fuzz mutants memcheck studies slurm load)
name=${1:?"campaign: ${ALL[*]}, all or list"}
shift

if [ "$name" = list ]; then
  for c in "${ALL[@]}"; do printf '%-9s %s\n' "$c" "$(sed -n '2s/^# //p' "scripts/campaign.d/$c.sh")"; done
  exit 0
fi
if [ "$name" = all ]; then
  rc=0
  for c in "${ALL[@]}"; do bash "$0" "$c" || rc=1; done
  exit "$rc"
fi
script=scripts/campaign.d/$name.sh
[ -f "$script" ] || { echo "no campaign '$name' (one of: ${ALL[*]}, all, list)" >&2; exit 2; }

export CARGO_TERM_COLOR=never
export GLIDER_ROOT=$PWD
export GLIDER_PYTHON="$PWD/target/venv/bin/python"
mkdir -p target/campaigns docs/campaigns
log=target/campaigns/$name.log
commit=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
# `+`: the tree that ran had changes beyond the campaigns' own records.
[ -z "$(git status --porcelain -- . ':!docs/campaigns' 2>/dev/null)" ] || commit="$commit+"
date_utc=$(date -u +%Y-%m-%dT%H:%MZ)
t0=$(date +%s)
rc=0
# The campaign's own output goes to its log and to the terminal; its figure lines are collected.
bash "$script" "$@" 2>&1 | tee "$log" || rc=${PIPESTATUS[0]}
duration=$(( $(date +%s) - t0 ))
figures=$(grep -E '^figure: ' "$log" | sed 's/^figure: //' | paste -sd ';' - | sed 's/;/; /g' || true)
result=passed
[ "$rc" -eq 0 ] || result="failed (exit $rc)"

record=docs/campaigns/$name.md
if [ ! -f "$record" ]; then
  {
    echo "# Campaign record: $name"
    echo
    echo "Written by \`bash scripts/campaign.sh $name\` (docs/testing.md): one row a run, newest last."
    echo
    echo "| commit | date (UTC) | duration | arguments | result | figures |"
    echo "|---|---|---|---|---|---|"
  } >"$record"
fi
args="${*:-(defaults)}"
echo "| \`$commit\` | $date_utc | ${duration} s | \`${args//|/\\|}\` | $result | ${figures//|/\\|} |" >>"$record"
echo "campaign $name: $result in ${duration} s; recorded in $record"
exit "$rc"
