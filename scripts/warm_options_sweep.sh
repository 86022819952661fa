#!/usr/bin/env bash
# Warm-start option candidates on recorded closed-loop runs: for each candidate, planner_bench
# --replay re-solves every recorded cycle with the config "default" (the recorded options) and
# the config "set" (default plus the candidate's --set options), and scripts/warm_iterations.py
# compares them (warm cycles in <= 3 iterations, iterations, failures, position and objective
# differences to default's plan of the same cycle). No wall-clock cutoff (iterations only).
# Usage: scripts/warm_options_sweep.sh OUT RUN_DIR...   (RUN_DIR: testbed run ... --record-problems)
#   PLANNER_BENCH=path overrides build/sim/planner_bench.
set -euo pipefail
out=${1:?usage: scripts/warm_options_sweep.sh OUT RUN_DIR...}
shift
bench=${PLANNER_BENCH:-build/sim/planner_bench}
here=$(dirname "$0")
candidates=(
  "warm_mu_init=1e-7" "warm_mu_init=1e-5" "warm_mu_init=1e-4" "warm_mu_init=1e-3"
  "mu_strategy=adaptive" "mu_strategy=adaptive ipopt.corrector_type=primal-dual"
  "ipopt.corrector_type=primal-dual"
  "warm_slack_push=1e-9" "warm_slack_push=1e-6" "warm_slack_push=1e-5" "warm_slack_push=1e-4"
  "warm_slack_push=1e-3" "warm_bound_push=1e-6 warm_mult_push=1e-6" "warm_mult_push=1e-5"
  "ipopt.acceptable_tol=1e-3 ipopt.acceptable_iter=1"
  "tol=1e-5" "tol=3e-5" "tol=1e-4" "tol=2e-4" "tol=3e-4" "tol=1e-3"
)
mkdir -p "$out"
echo "*Warm-start candidates: revision $(git describe --always --dirty), made by scripts/warm_options_sweep.sh on $# recorded runs*"
echo
echo "| candidate (--set) | warm cycles | ≤ 3 it | it p50 / p90 / max | iterations | no trajectory | not optimal | max position diff m (max / p99) | max abs objective diff (rel) |"
echo "|---|---|---|---|---|---|---|---|---|"
k=0
for c in "${candidates[@]}"; do
  k=$((k + 1))
  sets=()
  for s in $c; do sets+=(--set "$s"); done
  dir="$out/c$k"
  rm -rf "$dir"
  "$bench" --replay "$@" --out "$dir" --configs default,set --budget-ms 0 "${sets[@]}" > "$dir.log" 2>&1
  table=$(python3 "$here/warm_iterations.py" "$dir" default set)
  [ "$k" = 1 ] && echo "$table" | sed -n 3p | sed 's/^| default |/| (recorded options) |/'
  echo "$table" | sed -n 4p | sed "s/^| set |/| $c |/"
done
