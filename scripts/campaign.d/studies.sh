#!/usr/bin/env bash
# The studies campaign: every trade study of scenarios/*.yaml at full size (the combined matrix,
# the wing cases, seed-000 Table 3, the sensor-power sweep, both optimisations of every sensor
# power, the seed-000 differences, the currents, the waypoints in a cross current), run by `glider-studies run --docs`, which
# regenerates docs/studies.md, docs/plots/, the README's trade-study section and the committed
# result rows scenarios/studies/results/ that the test command's stage 50 (`glider-studies
# check`) compares its re-run rows against. Then it says what differs from the commit: "no diff"
# means the committed rows and documents are what the model gives; a diff names the files (the
# speed section of docs/studies.md, wall times of this machine, is not counted). Its figures go
# to docs/campaigns/studies.md.
#   bash scripts/campaign.sh studies        (JOBS=N for N threads; 2 by default)
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/studies-campaign
RESULTS=scenarios/studies/results
start=$(date +%s)
cargo build --release -j "${JOBS:-2}" -p glider-studies -p fmu-runner
cargo run --release -j "${JOBS:-2}" -p glider --bin pack-fmu -- target/fmu/Glider.fmu   # the current plant
target/release/glider-studies gen --check
rm -rf "$OUT"
status=0
target/release/glider-studies run --docs -o "$OUT" -j "${JOBS:-2}" || status=$?

# What the run changed against the commit. docs/studies.md counts without its speed section
# (the heading is glider_studies::docs::SPEED_HEADING).
without_speed() { sed '/^## 8\. Speed of this run/,$d'; }
changed=()
while IFS= read -r line; do
  f=${line:3}
  if [ "$f" = docs/studies.md ] && git cat-file -e HEAD:docs/studies.md 2>/dev/null &&
     cmp -s <(git show HEAD:docs/studies.md | without_speed) <(without_speed < docs/studies.md); then
    continue
  fi
  changed+=("$f")
done < <(git status --porcelain --untracked-files=all -- docs/studies.md docs/plots "$RESULTS" README.md)

# Cases run: every row of the batch and seed-difference summaries, every optimiser evaluation.
cases=$(python3 - "$RESULTS" <<'PY'
import csv, glob, os, sys
d = sys.argv[1]
n = 0
for f in glob.glob(os.path.join(d, "*.csv")):
    rows = list(csv.DictReader(open(f, newline="")))
    if f.endswith(".optimum.csv"):
        n += sum(int(r["evaluations"]) for r in rows)
    elif not f.endswith(".summary.csv"):  # the runs at the optima are evaluations already counted
        n += len(rows)
print(n)
PY
)
duration=$(( $(date +%s) - start ))
if [ "$status" -ne 0 ]; then
  result="failed (glider-studies exit $status)"
elif [ ${#changed[@]} -eq 0 ]; then
  result="no diff"
else
  result="differs: $(printf '%s, ' "${changed[@]}" | sed 's/, $//')"
fi

# scripts/campaign.sh appends these figures to the record, docs/campaigns/studies.md.
echo "figure: $cases cases run (every case of the batch studies and the seed-difference runs, every optimiser evaluation)"
echo "figure: $result"
[ "$result" = "no diff" ]   # a diff is a changed model: commit the regenerated files or find why
