#!/usr/bin/env bash
# The main job: installs what is missing, builds, then
#   1. the planner benchmark on the built-in problems (with its figures),
#   2. every shipped scenario in closed loop (one after the other, with images),
# and prints the table of outcome, latency and iterations per scenario.
# Results go to results/main_<time>/ (results/latest points at the newest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
out="results/main_$(date -u +%Y%m%d_%H%M%S)"
mkdir -p "$out/runs"
./build/sim/planner_bench --out "$out/planner_bench" --render "$@"
for s in scenarios/*.yaml; do
  name=$(basename "$s" .yaml)
  # Exit code 1 (another outcome than expected) is a result, not a failure of the job.
  ./build/sim/testbed run "$s" --out "$out/runs/$name" --render > "$out/runs/$name.log" 2>&1 || true
  tail -n 2 "$out/runs/$name.log"
done
echo
./build/sim/testbed report "$out"/runs/*/ --out "$out/scenarios.md" --hist "$out/latency_hist_all.png" || true
ln -sfn "$(basename "$out")" results/latest
echo "results in $out/ (planner_bench/summary.csv, runs/<scenario>/, scenarios.md, latency_hist_all.png)"
