#!/usr/bin/env python3
"""Warm-cycle iterations and plan quality of warm-start candidates, each against a tight solve.

Usage: scripts/warm_tail_table.py [--per-run] BASE CAND...
BASE is planner_bench --replay RUN... --configs tight,default --budget-ms 0 --out BASE; each CAND
is the same with --configs tight_set,set --set ... --out CAND (scripts/warm_tail_sweep.sh makes
them). Over the warm cycles (warm_offered = 1) of all runs, per candidate (BASE's default first):
the share solved in <= 3 iterations, iterations p50 / p90 / max and in all, cycles without a
trajectory; the plan's quality against the tight solve (tol 1e-8) from the same start
(dpos_m: the largest position difference of the states, p50 / p99 / max; dobj: the objective
above the tight solve's, p99 and max); and which local optimum the start leads to: the cycles
whose tight objective is lower / higher than BASE's tight objective by more than 1e-6
relative (a different start can end in another local optimum). Prints a Markdown table (with
--per-run also one row per run with each candidate's figures).
"""
import csv
import glob
import json
import os
import sys

SOLVED = {"optimal", "acceptable", "feasible_cutoff"}


def pct(v, q):
    v = sorted(v)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float("nan")


def load(out, cfg):
    runs = {}
    for f in sorted(glob.glob(f"{out}/replay/*/cycles_{cfg}.csv")):
        with open(f) as fh:
            runs[os.path.basename(os.path.dirname(f))] = {
                r["cycle"]: r for r in csv.DictReader(fh) if r["warm_offered"] == "1"}
    return runs


def label(out):
    try:
        with open(f"{out}/meta.json") as fh:
            sets = json.load(fh).get("set", [])
        return " ".join(sets) if sets else "(recorded options)"
    except OSError:
        return out


def row(name, rows, tight, base_tight):
    it = [int(r["iterations"]) for r in rows]
    fail = sum(r["status"] not in SOLVED for r in rows)
    dpos = [float(r["dpos_m"]) for r in rows if r["dpos_m"]]
    dobj = [float(r["dobj"]) for r in rows if r["dobj"]]
    lower = higher = 0
    for t, b in zip(tight, base_tight):
        if t and b and t["status"] in SOLVED and b["status"] in SOLVED:
            ft, fb = float(t["objective"]), float(b["objective"])
            lower += ft < fb - 1e-6 * abs(fb)
            higher += ft > fb + 1e-6 * abs(fb)
    n = max(1, len(it))
    return (f"| {name} | {len(it)} | {100 * sum(i <= 3 for i in it) / n:.1f} % | "
            f"{pct(it, 0.5)} / {pct(it, 0.9)} / {max(it, default=0)} | {sum(it)} | {fail} | "
            f"{pct(dpos, 0.5):.1e} / {pct(dpos, 0.99):.1e} / {max(dpos, default=0):.1e} | "
            f"{pct(dobj, 0.99):.1e} / {max(dobj, default=0):.1e} | {lower} / {higher} |")


def table(cands, runs_filter):
    base_t = cands[0][2]
    for name, cfg_runs, tight_runs in cands:
        rows, tight, bt = [], [], []
        for run, cyc in cfg_runs.items():
            if runs_filter and run not in runs_filter:
                continue
            for k, r in cyc.items():
                rows.append(r)
                tight.append(tight_runs.get(run, {}).get(k))
                bt.append(base_t.get(run, {}).get(k))
        print(row(name, rows, tight, bt))


HEAD = ("| candidate | warm cycles | ≤ 3 it | it p50 / p90 / max | iterations | no trajectory | "
        "dpos m vs own tight p50 / p99 / max | dobj vs own tight p99 / max | tight optimum lower / "
        "higher than base's |\n|---|---|---|---|---|---|---|---|---|")


def main():
    args = sys.argv[1:]
    per_run = "--per-run" in args
    args = [a for a in args if a != "--per-run"]
    base, cands_dirs = args[0], args[1:]
    cands = [(label(base), load(base, "default"), load(base, "tight"))]
    cands += [(label(d), load(d, "set"), load(d, "tight_set")) for d in cands_dirs]
    print(HEAD)
    table(cands, None)
    print(f"\n(warm cycles of {len(cands[0][1])} recorded runs: {', '.join(cands[0][1])})")
    if per_run:
        compact(cands)


def compact(cands):
    """One row per run: each candidate's share in <= 3 iterations, iterations p50 / p90, and
    its plans' p99 position difference and objective excess against its own tight solve."""
    names = " | ".join(f"{c[0]}: ≤ 3 it, p50 / p90, dpos p99 m, dobj p99" for c in cands)
    print(f"\n| run | warm cycles | {names} |\n" + "|---" * (2 + len(cands)) + "|")
    for run in cands[0][1]:
        cells = []
        for _, cfg_runs, _ in cands:
            rows = list(cfg_runs.get(run, {}).values())
            it = [int(r["iterations"]) for r in rows]
            dpos = [float(r["dpos_m"]) for r in rows if r["dpos_m"]]
            dobj = [float(r["dobj"]) for r in rows if r["dobj"]]
            cells.append(f"{100 * sum(i <= 3 for i in it) / max(1, len(it)):.1f} %, "
                         f"{pct(it, 0.5)} / {pct(it, 0.9)}, {pct(dpos, 0.99):.1e}, "
                         f"{pct(dobj, 0.99):.1e}")
        print(f"| {run} | {len(cands[0][1][run])} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
