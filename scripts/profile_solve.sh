#!/usr/bin/env bash
# Where the time per iteration of a solve goes, by part (factorization, solves, callbacks,
# allocation, Ipopt's own code), from a call-graph perf profile of planner_bench: cold (Fig. 5,
# each solve from a new Planner) and warm (the closed-loop replay of RUN_DIR if given, else 200
# self-replay cycles each of fig5_obstacle, s_curve and u_turn). Writes OUT/solve_{cold,warm}.md
# stamped with the revision. Usage: scripts/profile_solve.sh OUT [RUN_DIR...]. Needs perf.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/profile_solve.sh OUT [RUN_DIR...]}
shift
mkdir -p "$out"
rev=$(git describe --always --dirty)
bench=${PLANNER_BENCH:-./build/sim/planner_bench}
profile() {  # name, summary-row filter (awk regex on problem,config,mode), bench arguments
  local name=$1 filter=$2
  shift 2
  perf record -q -e cpu-clock -F 2000 --call-graph dwarf,16384 -o "$out/perf_$name.data" \
    "$bench" --out "$out/bench_$name" "$@" > /dev/null 2>&1
  # Time per iteration: total Ipopt time over total iterations of the rows (medians per row).
  local mpi
  mpi=$(awk -F, -v f="$filter" 'NR > 1 && ($1 "," $2 "," $3) ~ f && $18 != "" {
      s += $18 * $6; it += $6 } END { if (it > 0) printf "%.4f", s / it; else print "nan" }' \
    "$out/bench_$name/summary.csv")
  {
    echo "*Solve profile, $name: revision $rev, $(date -u +%F), made by scripts/profile_solve.sh*"
    echo "*($bench --out ... $*)*"
    echo
    perf report -i "$out/perf_$name.data" --children --sort sym -q -g none 2> /dev/null |
      python3 scripts/profile_solve.py "$mpi"
  } > "$out/solve_$name.md"
  echo "$out/solve_$name.md"
}
profile cold 'fig5_obstacle,default,cold' --only fig5_obstacle --configs default --cold-runs 30 \
  --warm-cycles 1 --budget-ms 0
if [ $# -gt 0 ]; then
  profile warm 'default,replay_warm' --replay "$@" --configs default --budget-ms 0
else
  profile warm 'default,self_replay' --only fig5_obstacle,s_curve,u_turn --configs default \
    --cold-runs 1 --warm-cycles 200 --budget-ms 0
fi
