#!/usr/bin/env python3
"""Before/after of the evaluation's cost on the real-map replays, from the output of
scripts/replay_ab.sh OUT BEFORE AFTER REPS RUN_DIR... (its OUT/{before,after}_K/replay/RUN/
cycles_default.csv). Per run (real_* only) and side, over the warm cycles (warm_offered 1): the
cycle's ms p50, the projections' ms per cycle (proj_ms, mean), the callbacks' ms per Ipopt
iteration (sum eval_ms / sum iterations), and planner_bench's own ms per iteration p50 and eval
share (the callbacks' share of Ipopt's time) of the run (summary.csv);
each the median over the REPS repetitions. Prints the median over the runs of each
figure and of its after/before ratio (with the ratios' range), then one row per run.
Usage: scripts/replay_ab_table.py OUT REPS (Markdown on stdout)."""
import csv
import glob
import os
import statistics
import sys


def figures(side_dir, run):
    with open(f"{side_dir}/replay/{run}/cycles_default.csv") as f:
        warm = [r for r in csv.DictReader(f) if r["warm_offered"] == "1"]
    with open(f"{side_dir}/summary.csv") as f:
        summ = [r for r in csv.DictReader(f) if r["problem"] == run and r["mode"] == "replay_warm"]
    its = sum(int(r["iterations"]) for r in warm)
    ev = sum(float(r["eval_ms"]) for r in warm)
    return {
        "ms": statistics.median(float(r["ms"]) for r in warm),
        "proj": statistics.mean(float(r["proj_ms"]) for r in warm),
        "eval_per_it": ev / its if its else float("nan"),
        "ms_per_it": float(summ[0]["ms_per_iter_p50"]),
        "eval_share": float(summ[0]["eval_share"]),
    }


def main():
    out, reps = sys.argv[1], int(sys.argv[2])
    runs = sorted(os.path.basename(os.path.dirname(f)) for f in
                  glob.glob(f"{out}/before_1/replay/real_*/cycles_default.csv"))
    keys = [("ms", "warm cycle ms p50"), ("proj", "projections ms per warm cycle (mean)"),
            ("eval_per_it", "callbacks ms per iteration (sums)"),
            ("ms_per_it", "ms per iteration p50 (summary.csv)"),
            ("eval_share", "eval share (summary.csv)")]
    fig = {}
    for side in ("before", "after"):
        for run in runs:
            per_rep = [figures(f"{out}/{side}_{k}", run) for k in range(1, reps + 1)]
            fig[side, run] = {k: statistics.median(r[k] for r in per_rep) for k, _ in keys}
    print(f"| figure (median over {len(runs)} real-map runs) | before | after | after / before:"
          " median (range) |")
    print("|---|---|---|---|")
    for k, name in keys:
        b = statistics.median(fig["before", r][k] for r in runs)
        a = statistics.median(fig["after", r][k] for r in runs)
        ratios = [fig["after", r][k] / fig["before", r][k] for r in runs]
        print(f"| {name} | {b:.3f} | {a:.3f} | {statistics.median(ratios):.2f} "
              f"({min(ratios):.2f}-{max(ratios):.2f}) |")
    print()
    print("| run | " + " | ".join(f"{name} before -> after" for _, name in keys) + " |")
    print("|---" * (1 + len(keys)) + "|")
    for r in runs:
        cells = [f"{fig['before', r][k]:.3f} -> {fig['after', r][k]:.3f}" for k, _ in keys]
        print(f"| {r} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
