#!/usr/bin/env bash
# Where the time of a warm replanning cycle goes, part by part (Ipopt's initialization, option
# reading, vector spaces, scaling evaluations, our callbacks, the LDL^T, corridor preparation,
# guess, result extraction; scripts/profile_warm_overhead.py), from call-graph perf profiles of
# planner_bench: (1) the 0-iteration warm solve (2000 self-replay cycles of cruise_6s, whose
# warm starts are already optimal) and (2) the closed-loop replay of a recorded real-map run
# (RUN_DIR, else real_bad_hersfeld recorded here with `testbed run ... --record-problems
# --iteration-budget 60 --no-plans`). Writes OUT/overhead_{zero_it,replay}.md stamped with the
# revision. Usage: scripts/profile_warm_overhead.sh OUT [RUN_DIR]. Needs perf (linux-perf).
# PLANNER_BENCH=path profiles another build's planner_bench; CONFIG=name another config.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/profile_warm_overhead.sh OUT [RUN_DIR]}
run=${2:-}
mkdir -p "$out"
rev=$(git describe --always --dirty)
bench=${PLANNER_BENCH:-./build/sim/planner_bench}
config=${CONFIG:-default}
if [ -z "$run" ]; then
  run="$out/rec_real_bad_hersfeld"
  rm -rf "$run"
  ./build/sim/testbed run scenarios/real_bad_hersfeld.yaml --out "$run" --record-problems \
    --iteration-budget 60 --no-plans > /dev/null
fi
record() {  # name, then the planner_bench arguments
  local name=$1
  shift
  perf record -q -e cpu-clock -F 4000 --call-graph dwarf,32768 -o "$out/perf_$name.data" \
    "$bench" --out "$out/bench_$name" --configs "$config" --budget-ms 0 "$@" > /dev/null 2>&1
}
report() {  # name, cycle ms, label
  {
    echo "*Warm-cycle profile, $3: revision $rev, $(date -u +%F), config $config, made by"
    echo "scripts/profile_warm_overhead.sh ($bench)*"
    echo
    perf script -i "$out/perf_$1.data" -F ip,sym 2> /dev/null |
      python3 scripts/profile_warm_overhead.py "$2" "$3"
  } > "$out/overhead_$1.md"
  echo "$out/overhead_$1.md"
}
record zero_it --only cruise_6s --cold-runs 1 --warm-cycles 2000
# The self-replay's median plan() time (its cycles are alike; the one cold solve is 1 in 2001).
ms=$(awk -F, -v c="$config" '$1 == "cruise_6s" && $2 == c && $3 == "self_replay" { print $10 }' \
  "$out/bench_zero_it/summary.csv")
iters=$(awk -F, -v c="$config" '$1 == "cruise_6s" && $2 == c && $3 == "self_replay" { print $6 }' \
  "$out/bench_zero_it/summary.csv")
report zero_it "$ms" "cruise_6s self-replay, 2000 warm cycles of $iters iterations (p50), ms p50"
record replay --replay "$run"
csv=$(ls "$out"/bench_replay/replay/*/cycles_"$config".csv)
# Every cycle's plan() is in the profile, so its shares apply to the mean cycle.
read -r mean p50 n it <<< "$(python3 - "$csv" << 'EOF'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ms = [float(r["ms"]) for r in rows]
warm = [r for r in rows if r["warm_started"] == "1"]
print(f"{sum(ms) / len(ms):.4f} {statistics.median(float(r['ms']) for r in warm):.4f} "
      f"{len(rows)} {statistics.median(int(r['iterations']) for r in warm):.0f}")
EOF
)"
report replay "$mean" "replay of $(basename "$run") ($n cycles; warm cycles: ms p50 $p50, \
iterations p50 $it), mean ms"
