#!/usr/bin/env python3
"""Warm-cycle iterations and plan quality of planner_bench --replay configs against the first.

Usage: scripts/warm_iterations.py [--per-run] BENCH_OUT [CONFIG...]
Reads BENCH_OUT/replay/<run>/cycles_<config>.csv (planner_bench --replay RUN... --configs
default,X --out BENCH_OUT). Per config, over the warm cycles (warm_offered = 1) of all runs: the
share solved in <= 3 iterations, iterations p50 / p90 / max, cycles without a trajectory
(failures) and not optimal, and against the first config's plan of the same cycle (dpos_m,
dobj columns): the largest position difference of the states [m] (max and p99 over the cycles)
and the objective difference (max |dobj| and max |dobj| / |objective|). Prints a Markdown table;
with --per-run also each run's share in <= 3 iterations and iterations p50 / max per config.
"""
import csv
import glob
import os
import sys

SOLVED = {"optimal", "acceptable", "feasible_cutoff"}


def pct(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float("nan")


def load(out, cfg):
    rows = []
    for f in sorted(glob.glob(f"{out}/replay/*/cycles_{cfg}.csv")):
        with open(f) as fh:
            rows += [r for r in csv.DictReader(fh) if r["warm_offered"] == "1"]
    return rows


def per_run(out, cfgs):
    print("\n| run | warm cycles | " + " | ".join(f"{c}: ≤ 3 it, p50 / max" for c in cfgs) + " |")
    print("|---" * (2 + len(cfgs)) + "|")
    for f in sorted(glob.glob(f"{out}/replay/*/cycles_{cfgs[0]}.csv")):
        run = os.path.basename(os.path.dirname(f))
        cells = []
        for cfg in cfgs:
            with open(f"{out}/replay/{run}/cycles_{cfg}.csv") as fh:
                it = [int(r["iterations"]) for r in csv.DictReader(fh) if r["warm_offered"] == "1"]
            cells.append(f"{100 * sum(i <= 3 for i in it) / max(1, len(it)):.0f} %, "
                         f"{pct(it, 0.5)} / {max(it, default=0)}")
        print(f"| {run} | {len(it)} | " + " | ".join(cells) + " |")


def main():
    args = sys.argv[1:]
    runs_too = "--per-run" in args
    args = [a for a in args if a != "--per-run"]
    out = args[0]
    cfgs = args[1:]
    if not cfgs:
        names = {os.path.basename(f)[7:-4] for f in glob.glob(f"{out}/replay/*/cycles_*.csv")}
        cfgs = sorted(names, key=lambda c: (c != "default", c))
    runs = len(glob.glob(f"{out}/replay/*/cycles_{cfgs[0]}.csv"))
    print(f"| config | warm cycles | ≤ 3 it | it p50 / p90 / max | iterations | no trajectory "
          f"| not optimal | max position diff m (max / p99) | max abs objective diff (rel) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for cfg in cfgs:
        rows = load(out, cfg)
        it = [int(r["iterations"]) for r in rows]
        le3 = sum(i <= 3 for i in it) / len(it)
        fail = sum(r["status"] not in SOLVED for r in rows)
        nonopt = sum(r["status"] != "optimal" for r in rows)
        dpos = [float(r["dpos_m"]) for r in rows if r.get("dpos_m")]
        rel = [abs(float(r["dobj"])) / max(1e-9, abs(float(r["objective"])))
               for r in rows if r.get("dobj")]
        dobj = [abs(float(r["dobj"])) for r in rows if r.get("dobj")]
        q = (f"{max(dpos):.2e} / {pct(dpos, 0.99):.2e}" if dpos else "-")
        o = (f"{max(dobj):.2e} ({max(rel):.1e})" if dobj else "-")
        print(f"| {cfg} | {len(it)} | {100 * le3:.1f} % | {pct(it, 0.5)} / {pct(it, 0.9)} / "
              f"{max(it)} | {sum(it)} | {fail} | {nonopt} | {q} | {o} |")
    print(f"\n(over the warm cycles of {runs} recorded runs in {out}; differences against "
          f"{cfgs[0]}'s plan of the same cycle)")
    if runs_too:
        per_run(out, cfgs)


if __name__ == "__main__":
    main()
