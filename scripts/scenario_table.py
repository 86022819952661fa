#!/usr/bin/env python3
"""The README's table of the shipped scenarios from the runs of scripts/scenario_table.sh.

Reads DIR/runs/*/summary.json (runs made with --iteration-budget 60, so every figure written here
is deterministic: outcome, simulated time, cycles, failed cycles, cycles that used the whole
budget, iterations, clearances) and
writes DIR/scenarios.md, stamped with the revision the runs were made at (DIR/revision).
Usage: scripts/scenario_table.py DIR
"""
import csv
import json
import os
import sys

BUDGET = 60  # --iteration-budget of scripts/scenario_table.sh


def fmt(v, prec=2):
    return "-" if v is None else f"{v:.{prec}f}"


def main(d):
    with open(os.path.join(d, "revision")) as f:
        revision = f.read().strip()
    runs = sorted(f[:-4] for f in os.listdir(os.path.join(d, "runs")) if f.endswith(".log"))
    rows, ok, cycles = [], 0, 0
    for name in runs:
        path = os.path.join(d, "runs", name, "summary.json")
        if not os.path.isfile(path):
            # A run that did not finish counts against the table, with its log named.
            rows.append(f"| {name} | no summary.json (see runs/{name}.log) | | | | | | | | | |")
            continue
        with open(path) as f:
            s = json.load(f)
        # Cycles whose solve (or stall retry) used the whole budget: with the 50 ms wall clock
        # instead, these are the ones near the cutoff (about 0.8 ms an iteration on this machine).
        at_budget = 0
        with open(os.path.join(d, "runs", name, "cycles.csv")) as f:
            for c in csv.DictReader(f):
                it, retry = int(c["iterations"]), int(c["retry_iterations"])
                at_budget += it - retry >= BUDGET or retry >= BUDGET
        ok += s["outcome"] == s["expected"]
        cycles += s["cycles"]
        clr = s["min_clearance_m"]
        rows.append(f"| {name} | {s['outcome']} | {s['expected']} | {s['sim_time_s']:.1f} | "
                    f"{s['cycles']} | {s['planner_failed_cycles']} | {at_budget} | {s['retried_cycles']} | "
                    f"{s['iterations']['p50']:.0f} / {s['iterations']['max']:.0f} | "
                    f"{fmt(clr['parked'])} | {fmt(clr['traffic'])} |")
    out = [f"*Every `scenarios/*.yaml` run with `--iteration-budget 60 --no-plans` (as campaigns run "
           f"them; the figures do not depend on the machine), revision {revision}. Made by "
           f"`scripts/scenario_table.sh`.*", "",
           "| scenario | outcome | expected | sim s | cycles | failed | at budget | retried | "
           "iterations p50 / max | min clearance parked m | min clearance traffic m |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    out += rows
    out += ["", f"{len(rows)} runs, {ok} with their expected outcome, {cycles} cycles."]
    with open(os.path.join(d, "scenarios.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    print("\n".join(out))
    return 0 if ok == len(rows) else 1


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: scripts/scenario_table.py DIR")
    sys.exit(main(sys.argv[1]))
