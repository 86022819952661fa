#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the planner benchmark on the built-in
# problems, writing results/planner_bench/ (summary.csv, per-problem trajectories, corridors).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
./build/sim/planner_bench --out results/planner_bench "$@"
echo "results in results/planner_bench/"
