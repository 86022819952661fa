#!/usr/bin/env bash
# Issue 10's per-solve overhead, configs side by side in the same runs (the first is the
# reference of the ratios): `planner_bench --quick` on the built-in problems (ms per iteration
# cold), 2000 self-replay cycles of cruise_6s (the 0-iteration warm solve) and `--replay` of
# recorded closed-loop runs (warm-cycle ms p50 of the real-map runs), both without the
# wall-clock cutoff; tables by scripts/overhead_ab.py into OUT/overhead_ab.md, stamped with
# the revision. Usage: scripts/overhead_ab.sh OUT CONFIGS RUN_DIR... (CONFIGS comma-separated,
# e.g. no_structure_reuse,default,no_nlp_scaling).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/overhead_ab.sh OUT CONFIGS RUN_DIR...}
configs=${2:?configs}
shift 2
rev=$(git describe --always --dirty)
bench=${PLANNER_BENCH:-./build/sim/planner_bench}
mkdir -p "$out"
"$bench" --quick --configs "$configs" --budget-ms 0 --out "$out/quick" > /dev/null 2>&1
"$bench" --only cruise_6s --cold-runs 1 --warm-cycles 2000 --configs "$configs" --budget-ms 0 \
  --out "$out/zero_it" > /dev/null 2>&1
"$bench" --replay "$@" --configs "$configs" --budget-ms 0 --out "$out/replay" > /dev/null 2>&1
{
  echo "*Per-solve overhead A/B: revision $rev, $(date -u +%F), $(nproc) threads, made by"
  echo "scripts/overhead_ab.sh (planner_bench --quick, cruise_6s x 2000 warm cycles, --replay of $# runs; no cutoff)*"
  echo
  python3 scripts/overhead_ab.py "$out/quick" "$out/zero_it" "$out/replay" ${configs//,/ }
} > "$out/overhead_ab.md"
echo "$out/overhead_ab.md"
