#!/usr/bin/env bash
# A/B of two planner_bench builds on recorded closed-loop runs: each build re-solves every
# recorded cycle (planner_bench --replay, default config), the two alternating REPS times so that
# both see the same machine load; prints per run the medians (over the repetitions) of the warm
# cycles' figures from summary.csv, before -> after, and whether every cycle's status, iterations
# and objective (17 digits) are the same for both builds (results identical).
# Usage: scripts/replay_ab.sh OUT BENCH_BEFORE BENCH_AFTER REPS RUN_DIR...
#   (RUN_DIR: testbed run ... --record-problems; a build of another revision: its planner_bench)
set -euo pipefail
out=${1:?usage: scripts/replay_ab.sh OUT BENCH_BEFORE BENCH_AFTER REPS RUN_DIR...}
before=$2 after=$3 reps=$4
shift 4
mkdir -p "$out"
for k in $(seq 1 "$reps"); do
  for side in before after; do
    bench=$before
    [ "$side" = after ] && bench=$after
    rm -rf "$out/${side}_$k"
    "$bench" --replay "$@" --out "$out/${side}_$k" --configs default > /dev/null 2>&1
  done
done
python3 - "$out" "$reps" "$(git describe --always --dirty)" << 'EOF'
import csv, glob, os, statistics, sys
out, reps, rev = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def rows(side, k):
    with open(f"{out}/{side}_{k}/summary.csv") as f:
        return {r["problem"]: r for r in csv.DictReader(f) if r["mode"] == "replay_warm"}
def med(side, name, col):
    return statistics.median(float(rows(side, k)[name][col]) for k in range(1, reps + 1))
cols = [("ms_p50", "cycle ms p50"), ("solve_ms_p50", "Ipopt ms p50"), ("prep_ms_p50", "prep ms p50"),
        ("ms_per_iter_p50", "ms per it"), ("eval_share", "eval share"), ("proj_share", "projection share")]
print(f"*Replay A/B: revision {rev}, {reps} alternating repetitions, medians; made by "
      f"scripts/replay_ab.sh*\n")
print("| run | warm cycles | identical | " + " | ".join(c[1] + " before -> after" for c in cols) + " |")
print("|---" * (3 + len(cols)) + "|")
for name in sorted(rows("before", 1)):
    same = "yes"
    for f in glob.glob(f"{out}/before_1/replay/{name}/cycles_default.csv"):
        g = f.replace(f"{out}/before_1", f"{out}/after_1")
        with open(f) as a, open(g) as b:
            ra, rb = list(csv.DictReader(a)), list(csv.DictReader(b))
        # Without the objective column (an older planner_bench) only status and iterations.
        full = all("objective" in r for r in ra[:1] + rb[:1])
        key = lambda r: (r["status"], r["iterations"], r["objective"] if full else None)
        same = ("yes" if full else "iterations") if list(map(key, ra)) == list(map(key, rb)) else "NO"
    cells = [f"{med('before', name, c):.3f} -> {med('after', name, c):.3f}" for c, _ in cols]
    print(f"| {name} | {rows('before', 1)[name]['runs']} | {same} | " +
          " | ".join(cells) + " |")
EOF
