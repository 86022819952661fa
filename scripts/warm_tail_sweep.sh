#!/usr/bin/env bash
# Warm-start tail candidates on recorded closed-loop runs, each measured against a tight solve.
# planner_bench --replay re-solves every recorded cycle with the recorded options ("default")
# and a tight solve (tol 1e-8) from the same start ("tight"), then for each candidate
# warm_tail_steps=L the config "set" and its own tight solve ("tight_set");
# scripts/warm_tail_table.py compares them. No wall-clock cutoff (iterations only).
# Usage: scripts/warm_tail_sweep.sh OUT "L1 L2 ..." RUN_DIR...
#   (RUN_DIR: testbed run ... --record-problems; PLANNER_BENCH=path overrides the bench)
set -euo pipefail
out=${1:?usage: scripts/warm_tail_sweep.sh OUT "L1 L2 ..." RUN_DIR...}
tails=${2:?tail lengths}
shift 2
bench=${PLANNER_BENCH:-build/sim/planner_bench}
here=$(dirname "$0")
mkdir -p "$out"
rm -rf "$out/base"
"$bench" --replay "$@" --out "$out/base" --configs tight,default --budget-ms 0 > "$out/base.log" 2>&1
dirs=()
for L in $tails; do
  rm -rf "$out/L$L"
  "$bench" --replay "$@" --out "$out/L$L" --configs tight_set,set --budget-ms 0 \
    --set "warm_tail_steps=$L" > "$out/L$L.log" 2>&1
  dirs+=("$out/L$L")
done
echo "*Warm-start tails: revision $(git describe --always --dirty), made by scripts/warm_tail_sweep.sh on $# recorded runs*"
echo
python3 "$here/warm_tail_table.py" --per-run "$out/base" "${dirs[@]}"
