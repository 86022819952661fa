#!/usr/bin/env python3
"""Before/after figures of issue 10's per-solve overhead work from one planner_bench run of each
kind (scripts/overhead_ab.sh): per config, as medians, the 0-iteration warm solve (cruise_6s
self-replay of ZERO_IT_OUT: plan() ms p50 and Ipopt's solve ms p50), ms per iteration cold on the built-in
problems (median over the problems of their ms_per_iter_p50) and the warm-cycle ms p50 of each
real-map replay (runs named real_*; median over the runs), each with its ratio to the first
config. Usage: scripts/overhead_ab.py QUICK_OUT ZERO_IT_OUT REPLAY_OUT CONFIG... (Markdown on stdout)."""
import csv
import glob
import os
import statistics
import sys


def summary(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def replay_p50(out, cfg):
    per_run = {}
    for f in sorted(glob.glob(f"{out}/replay/real_*/cycles_{cfg}.csv")):
        with open(f) as fh:
            warm = [float(r["ms"]) for r in csv.DictReader(fh) if r["warm_offered"] == "1"]
        if warm:
            per_run[os.path.basename(os.path.dirname(f))] = statistics.median(warm)
    return per_run


def main():
    quick, zero_it, replay, cfgs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    rows = summary(f"{quick}/summary.csv")
    zero_rows = summary(f"{zero_it}/summary.csv")
    fig = {}
    for cfg in cfgs:
        zero = [r for r in zero_rows if r["problem"] == "cruise_6s" and r["config"] == cfg
                and r["mode"] == "self_replay"][0]
        cold = [float(r["ms_per_iter_p50"]) for r in rows
                if r["config"] == cfg and r["mode"] == "cold" and r["ms_per_iter_p50"]]
        fig[cfg] = {"zero_ms": float(zero["ms_p50"]), "zero_solve": float(zero["solve_ms_p50"]),
                    "zero_it": zero["iter_max"], "cold_mpi": statistics.median(cold),
                    "replay": replay_p50(replay, cfg)}
    base = fig[cfgs[0]]
    runs = sorted(base["replay"])
    print("| config | 0-it warm solve: plan() ms p50 (ratio) | its Ipopt solve ms p50 (ratio) |"
          " cold ms per iteration, median over problems (ratio) |"
          f" real-map replay warm cycle ms p50, median over {len(runs)} runs (median ratio,"
          " range) |")
    print("|---|---|---|---|---|")
    for cfg in cfgs:
        f = fig[cfg]
        ratios = [f["replay"][r] / base["replay"][r] for r in runs if r in f["replay"]]
        med = statistics.median(f["replay"][r] for r in runs if r in f["replay"])
        print(f"| {cfg} | {f['zero_ms']:.3f} ({f['zero_ms'] / base['zero_ms']:.2f}) | "
              f"{f['zero_solve']:.3f} ({f['zero_solve'] / base['zero_solve']:.2f}) | "
              f"{f['cold_mpi']:.3f} ({f['cold_mpi'] / base['cold_mpi']:.2f}) | "
              f"{med:.2f} ({statistics.median(ratios):.2f}, {min(ratios):.2f}-{max(ratios):.2f}) |")
    print()
    print("| run | " + " | ".join(f"{c} warm ms p50" for c in cfgs) + " |")
    print("|---" * (1 + len(cfgs)) + "|")
    for r in runs:
        cells = [f"{fig[c]['replay'].get(r, float('nan')):.2f}" for c in cfgs]
        print(f"| {r} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
