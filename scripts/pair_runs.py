#!/usr/bin/env python3
"""Pairs the runs of two folders by name: outcome, simulated time, holds, failed cycles, reasons.

BEFORE and AFTER each hold run folders (`testbed run X --out DIR/NAME`); every NAME with a
summary.json on both sides is one row, marked `changed` where outcome, simulated time, holds or
failed cycles differ. The table is stamped with the executables' revisions (run.json's
git_revision of each side). Made for single runs with --iteration-budget 60, whose figures are
deterministic.
Usage: scripts/pair_runs.py BEFORE AFTER [--out table.md]
"""
import argparse
import json
import os


def load(d, name):
    path = os.path.join(d, name, "summary.json")
    if not os.path.isfile(path):
        return None
    s = json.load(open(path))
    with open(os.path.join(d, name, "run.json")) as f:
        s["revision"] = json.load(f).get("git_revision", "?")
    return s


def cells(s):
    return [s["outcome"], f"{s['sim_time_s']:.1f}", str(s.get("traffic_holds", 0)),
            str(s.get("planner_failed_cycles", 0))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--out")
    a = ap.parse_args()
    names = sorted(n for n in os.listdir(a.after) if load(a.after, n) and load(a.before, n))
    revs = [set(), set()]
    lines = ["| run | before: outcome, t [s], holds, failed | after: outcome, t [s], holds, failed "
             "| changed | after: reason | before: reason, where another |",
             "|---|---|---|---|---|---|"]
    changed = 0
    for n in names:
        b, f = load(a.before, n), load(a.after, n)
        revs[0].add(b["revision"])
        revs[1].add(f["revision"])
        diff = cells(b) != cells(f)
        changed += diff
        lines.append(f"| {n} | {', '.join(cells(b))} | {', '.join(cells(f))} | "
                     f"{'changed' if diff else ''} | {f['reason']} | "
                     f"{b['reason'] if b['reason'] != f['reason'] else ''} |")
    lines.append("")
    lines.append(f"*{len(names)} runs, {changed} changed; before at {', '.join(sorted(revs[0]))}, "
                 f"after at {', '.join(sorted(revs[1]))}. Made by `scripts/pair_runs.py`.*")
    text = "\n".join(lines) + "\n"
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
