#!/usr/bin/env python3
"""Random scenarios on the real maps (issue 8): draw N seeds per family with `testbed draw`, run
each with `testbed run --iteration-budget 60 --no-plans`, and classify what did not succeed by
the issue's classes. Prints a Markdown table stamped with the git revision and writes it, with
one line per run, into OUT/table.md and OUT/runs.csv. $TESTBED overrides the executable.

usage: scripts/random_runs.py [--seeds N] [--first K] [--jobs J] [--out DIR] [FAMILY.yaml ...]
"""
import argparse
import concurrent.futures as cf
import csv
import glob
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TESTBED = os.environ.get("TESTBED", os.path.join(ROOT, "build", "sim", "testbed"))
DEFAULT = ["scenarios/families/berlin_passable.yaml", "scenarios/families/hersfeld_passable.yaml"]

CLASSES = [
    ("ok", "expected outcome"),
    ("2", "class 2: corridor sides fold (sides cross / reversed)"),
    ("3", "class 3: blocked lane ends as planner_failure (infeasible)"),
    ("5", "class 5: stuck before a turn the car cannot make"),
    ("1", "class 1: stall (stuck, nothing asks to stop)"),
    ("blocked", "stuck at a corridor block in a passable draw"),
    ("timeout_fail", "planner_failure by solver timeouts"),
    ("other_fail", "planner_failure, other status"),
    ("collision", "collision"),
    ("off_road", "off_road"),
    ("timeout", "timeout (duration over)"),
    ("error", "error"),
]


def classify(run_dir):
    s = json.load(open(os.path.join(run_dir, "summary.json")))
    outcome, reason = s.get("outcome", "error"), s.get("reason", "")
    if outcome == s.get("expected"):
        return "ok", outcome, reason
    messages = ""
    cyc = os.path.join(run_dir, "cycles.csv")
    if os.path.exists(cyc):
        messages = open(cyc).read()
    if "sides cross" in reason or "sides cross" in messages or "reversed" in reason:
        return "2", outcome, reason
    if outcome == "planner_failure":
        if "infeasible" in reason:
            return "3", outcome, reason
        if "timeout" in reason:
            return "timeout_fail", outcome, reason
        return "other_fail", outcome, reason
    if outcome == "stuck":
        if "turn" in reason:
            return "5", outcome, reason
        if "corridor blocked" in reason:
            return "blocked", outcome, reason
        return "1", outcome, reason
    return outcome if outcome in dict(CLASSES) else "error", outcome, reason


def one(family, seed, out):
    name = os.path.splitext(os.path.basename(family))[0]
    scen = os.path.join(out, "scenarios", f"{name}_{seed}.yaml")
    run_dir = os.path.join(out, "runs", f"{name}_{seed}")
    if not os.path.exists(os.path.join(run_dir, "summary.json")):
        subprocess.run([TESTBED, "draw", family, "--seed", str(seed), "--out", scen], check=True,
                       stdout=subprocess.DEVNULL)
        subprocess.run(["rm", "-rf", run_dir])
        subprocess.run([TESTBED, "run", scen, "--out", run_dir, "--iteration-budget", "60",
                        "--no-plans"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if not os.path.exists(os.path.join(run_dir, "summary.json")):
        return name, seed, "error", "error", "no summary.json"
    return (name, seed) + classify(run_dir)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("families", nargs="*", default=DEFAULT)
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--first", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    rev += "+dirty" if dirty else ""
    out = a.out or os.path.join(ROOT, "results", "random", rev)
    os.makedirs(os.path.join(out, "scenarios"), exist_ok=True)
    fams = [os.path.join(ROOT, f) if not os.path.isabs(f) else f for f in a.families]
    jobs = [(f, s) for f in fams for s in range(a.first, a.first + a.seeds)]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(lambda j: one(j[0], j[1], out), jobs))
    names = sorted({r[0] for r in rows})
    # The executable's own revision (each run's run.json), which TESTBED may set apart from the
    # checkout's.
    exe_revs = set()
    for run_json in glob.glob(os.path.join(out, "runs", "*", "run.json")):
        try:
            exe_revs.add(json.load(open(run_json)).get("git_revision", "?"))
        except (OSError, ValueError):
            exe_revs.add("?")
    exe = ", ".join(sorted(exe_revs)) or "?"
    md = [f"Random runs at revision {rev} (the checkout; the executable's: {exe}): seeds "
          f"{a.first}..{a.first + a.seeds - 1} per family, "
          "`testbed run --iteration-budget 60 --no-plans` (scripts/random_runs.py).", "",
          "| class | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    for key, label in CLASSES:
        counts = [sum(1 for r in rows if r[0] == n and r[2] == key) for n in names]
        if key == "ok" or any(counts):
            md.append(f"| {label} | " + " | ".join(f"{c} / {a.seeds}" for c in counts) + " |")
    text = "\n".join(md) + "\n"
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(text)
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["family", "seed", "class", "outcome", "reason"])
        w.writerows(sorted(rows))
    print(text)
    print("runs:", os.path.join(out, "runs.csv"))


if __name__ == "__main__":
    sys.exit(main())
