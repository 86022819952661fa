#!/usr/bin/env bash
# The benchmark job (the figures of the README's planner and closed-loop tables): installs what
# is missing, builds, then
#   1. the planner benchmark on the built-in problems (with its figures),
#   2. every shipped scenario in closed loop (one after the other, with images, recording every
#      cycle's planning problem),
#   3. the closed-loop replay: every recorded cycle re-solved warm (planner_bench --replay),
# prints the table of outcome, latency and iterations per scenario and writes the README's
# tables (scripts/bench_tables.py -> tables.md).
# Results go to results/bench_<time>/ (results/latest_bench points at the newest).
# BENCH_RENDER=0 skips step 2's images (the figures do not depend on them; drawing them takes
# most of the step's time).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
out="results/bench_$(date -u +%Y%m%d_%H%M%S)"
mkdir -p "$out/runs"
# Iterations without a wall-clock cutoff, so that they do not depend on the machine's load.
./build/sim/planner_bench --out "$out/planner_bench" --render --budget-ms 0 "$@"
render=(--render)
[ "${BENCH_RENDER:-1}" = 0 ] && render=()
for s in scenarios/*.yaml; do
  name=$(basename "$s" .yaml)
  # Exit code 1 (another outcome than expected) is a result, not a failure of the job.
  ./build/sim/testbed run "$s" --out "$out/runs/$name" "${render[@]}" --record-problems > "$out/runs/$name.log" 2>&1 || true
  tail -n 2 "$out/runs/$name.log"
done
echo
./build/sim/testbed report "$out"/runs/*/ --out "$out/scenarios.md" --hist "$out/latency_hist_all.png" || true
./build/sim/planner_bench --replay "$out"/runs/*/ --out "$out/replay" \
  --configs default,no_smoothing,no_resampling,raw_corridor > "$out/replay.log"
python3 scripts/bench_tables.py "$out"
ln -sfn "$(basename "$out")" results/latest_bench
echo "results in $out/ (planner_bench/summary.csv, runs/<scenario>/, replay/summary.csv, scenarios.md, tables.md, latency_hist_all.png)"
