#!/usr/bin/env bash
# Where a solve's time goes: perf (software cpu-clock sampling; this VM has no hardware
# counters) over planner_bench, cold (60 solves of the Fig. 5 case, each from a new Planner) and
# warm (the closed-loop replay of one recorded run if given, else 200 self-replay cycles).
# Writes OUT/profile_{cold,warm}.txt: shares by part of a solve, by library and by function,
# stamped with the revision. Usage: scripts/profile.sh OUT [RUN_DIR_WITH_problems.bin]
# Needs perf (Debian: linux-perf).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/profile.sh OUT [RUN_DIR]}
run=${2:-}
mkdir -p "$out"
rev=$(git describe --always --dirty)
bench=${PLANNER_BENCH:-./build/sim/planner_bench}  # another build: PLANNER_BENCH=path
profile() {  # name, then the planner_bench arguments
  local name=$1
  shift
  perf record -q -e cpu-clock -F 4000 -o "$out/perf_$name.data" "$bench" "$@" > /dev/null 2>&1
  {
    echo "# perf cpu-clock profile, $name, revision $rev, $(date -u +%F), made by scripts/profile.sh"
    echo "# $bench $*"
    echo "## by part (scripts/profile_parts.py)"
    perf report -i "$out/perf_$name.data" --sort dso,sym -q 2> /dev/null | python3 scripts/profile_parts.py || true
    echo "## by library"
    perf report -i "$out/perf_$name.data" --sort dso -q 2> /dev/null | head -12 || true
    echo "## by function (top 40)"
    perf report -i "$out/perf_$name.data" --sort sym -q 2> /dev/null | cut -c1-140 | head -40 || true
  } > "$out/profile_$name.txt"
  echo "$out/profile_$name.txt"
}
profile cold --out "$out/bench_cold" --only fig5_obstacle --configs default --cold-runs 60 \
  --warm-cycles 1 --budget-ms 0
if [ -n "$run" ]; then
  profile warm --out "$out/bench_warm" --replay "$run" --configs default
else
  profile warm --out "$out/bench_warm" --only fig5_obstacle,s_curve,u_turn --configs default \
    --cold-runs 1 --warm-cycles 200 --budget-ms 0
fi
