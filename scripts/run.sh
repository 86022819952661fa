#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default campaign
# (scenarios/campaigns/default.yaml: every shipped scenario, sweeps, random scenarios on both
# real-world maps) two runs at a time, then prints where its report is.
# Results go to results/campaign_<time>/ (results/latest points at the newest).
#   bash scripts/run.sh [CAMPAIGN.yaml] [--jobs N]
set -euo pipefail
cd "$(dirname "$0")/.."
campaign=scenarios/campaigns/default.yaml
jobs=$(nproc)
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=${2:?}; shift 2 ;;
    *) campaign=$1; shift ;;
  esac
done
bash scripts/install_deps.sh
bash scripts/build.sh
out="results/campaign_$(date -u +%Y%m%d_%H%M%S)"
rc=0
./build/sim/testbed campaign "$campaign" --out "$out" --jobs "$jobs" || rc=$?
# Exit code 1 (some runs ended otherwise than expected) is a result, not a failure of the job.
[ "$rc" -le 1 ] || exit "$rc"
ln -sfn "$(basename "$out")" results/latest
echo "report: $(pwd)/$out/report.html"
