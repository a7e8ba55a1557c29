#!/usr/bin/env bash
# The runner under load: 100, 1,000 and 10,000 cases of a C fixture, in-process and in worker processes (wall time, peak memory, folder size).
#   bash scripts/campaign.sh load [N...]   (default 100 1000 10000; scripts/load-study.sh)
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/load-study.sh "$@" | tee target/campaigns/load.tsv
tail -n +2 target/campaigns/load.tsv | while IFS=$'\t' read -r n iso wall rss folder; do
  echo "figure: $n cases $iso: $wall s, peak $rss MB, folder $folder"
done
