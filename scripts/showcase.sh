#!/usr/bin/env bash
# Refreshes the small image showcase in results/showcase/ from a main-job result folder
# (default results/latest_bench, made by scripts/bench.sh). Renders from the runs' files alone.
set -euo pipefail
cd "$(dirname "$0")/.."
src="${1:-results/latest_bench}"
dst=results/showcase
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$dst"
# A scene and its profile: straight_parked_car (the paper's Fig. 5 case in closed loop), cycle 60.
cp -r "$src/runs/straight_parked_car" "$tmp/spc" && rm -rf "$tmp/spc/images" "$tmp/spc/video.avi"
./build/sim/testbed render "$tmp/spc" --cycle 60 --window 70 --size 1000x500 > /dev/null
cp "$tmp/spc/images/cycle_0060.png" "$dst/scene_straight_parked_car_0060.png"
cp "$tmp/spc/images/profile_cycle_0060.png" "$dst/profile_straight_parked_car_0060.png"
# The whole-run overview of the Berlin run.
cp "$src/runs/real_berlin_curbstops/images/overview.png" "$dst/overview_real_berlin_curbstops.png"
# Histograms over every cycle of every shipped scenario, and the executed profile of one run.
cp "$src/latency_hist_all.png" "$dst/latency_hist_all_scenarios.png"
cp "$src/runs/junction_turn_parked/images/profile_run.png" "$dst/profile_run_junction_turn_parked.png"
# The planner benchmark's Fig. 5 problem, cold solution.
cp "$src/planner_bench/fig5_obstacle/scene.png" "$dst/bench_fig5_obstacle_scene.png"
cp "$src/planner_bench/fig5_obstacle/profile.png" "$dst/bench_fig5_obstacle_profile.png"
# The revision the images were made at (the runs' own record).
python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['git_revision'])" \
  "$src/runs/straight_parked_car/run.json" > "$dst/REVISION"
ls -la "$dst"
