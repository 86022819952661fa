#!/usr/bin/env python3
"""Two runs of the same campaign compared run by run (before and after a change).

  scripts/campaign_pair.py BEFORE AFTER [--family-only] [--across-configs]

AFTER is a finished campaign folder (`testbed campaign ... --out DIR`: its runs.csv). BEFORE is
one too, or a results/campaigns/*.md file made by `scripts/campaign_tables.py DIR --failures`
(its failure table lists every run that did not end as expected; every other run of AFTER's
plan counts as having ended as expected before, if it was in the plan then: a family draw, or a
scenario file that `git ls-tree` finds in scenarios/ at the table's revision). Runs are paired by their case name (the run id
without the scenario's hash); a case whose hash differs was drawn differently (a change to what
the draw measures) and is listed apart. Prints Markdown: the 2x2 table, McNemar's exact p
(two-sided, over the discordant pairs) and the cases that changed, by family.
--across-configs pairs runs of different configurations of the same cases (their ids without the
configuration's name): a campaign with a planner option against the default campaign. Runs of one
case that differ only by their hash (a sweep's points) pair as one, in either mode.
"""
import csv
import math
import os
import re
import subprocess
import sys


ACROSS_CONFIGS = "--across-configs" in sys.argv


def case_of(run_id):
    # berlin_passable-5.default.8a3078313d35 -> (berlin_passable-5.default, 8a3078313d35), or
    # with --across-configs (berlin_passable-5, 8a3078313d35)
    parts = run_id.rsplit(".", 1)
    case, h = (parts[0], parts[1]) if len(parts) == 2 else (run_id, "")
    if ACROSS_CONFIGS:
        case = case.rsplit(".", 1)[0]
    return case, h


def read_dir(d):
    out = {}
    for r in csv.DictReader(open(os.path.join(d, "runs.csv"))):
        case, h = case_of(r["id"])
        ok = r["outcome"] != "" and r["outcome"] == r["expect"]
        out[case] = {"hash": h, "ok": ok, "outcome": r["outcome"], "family": r["family"],
                     "scenario": r["scenario"]}
    return out


def read_md_failures(path):
    fails = {}
    for line in open(path):
        m = re.match(r"\| `([^`]+)` \| (\w+) \((\w+)\)", line)
        if m:
            case, h = case_of(m.group(1))
            fails[case] = {"hash": h, "outcome": m.group(2), "expect": m.group(3)}
    return fails


def scenarios_at(md_path):
    # The revision the table was made at (its stamp), and the scenario files there.
    m = re.search(r"revision ([0-9a-f]{7,40})", open(md_path).read())
    if not m:
        sys.exit(f"{md_path}: no revision stamp")
    out = subprocess.run(["git", "ls-tree", "--name-only", m.group(1), "scenarios/"],
                         capture_output=True, text=True, check=True).stdout
    return {os.path.basename(f)[:-5] for f in out.split() if f.endswith(".yaml")}


def mcnemar_exact(b, c):
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    p = sum(math.comb(n, i) for i in range(k + 1)) / 2.0**n
    return min(1.0, 2.0 * p)


def main(argv):
    before_src, after_dir = argv[1], argv[2]
    after = read_dir(after_dir)
    if os.path.isdir(before_src):
        before = read_dir(before_src)
    else:
        fails = read_md_failures(before_src)
        files = scenarios_at(before_src)
        before = {}
        for case, a in after.items():
            f = fails.get(case)
            if not a["family"] and f is None and a["scenario"] not in files:
                continue
            before[case] = {"hash": f["hash"] if f else None, "ok": f is None,
                            "outcome": f["outcome"] if f else "as expected",
                            "family": a["family"]}
    only_family = "--family-only" in argv
    pairs = {"both": 0, "gained": [], "lost": [], "neither": 0}
    redrawn, unpaired = [], []
    for case, a in sorted(after.items()):
        if only_family and not a["family"]:
            continue
        b = before.get(case)
        if b is None:
            unpaired.append(case)
            continue
        # Across configurations every hash differs (it covers the configuration).
        if not ACROSS_CONFIGS and b["hash"] is not None and b["hash"] != a["hash"]:
            redrawn.append(case)
        if b["ok"] and a["ok"]:
            pairs["both"] += 1
        elif a["ok"]:
            pairs["gained"].append(case)
        elif b["ok"]:
            pairs["lost"].append((case, a["outcome"]))
        else:
            pairs["neither"] += 1
    g, l = len(pairs["gained"]), len(pairs["lost"])
    print("| | after as expected | after not |")
    print("|---|---|---|")
    print(f"| before as expected | {pairs['both']} | {l} |")
    print(f"| before not | {g} | {pairs['neither']} |")
    print(f"\n{g} gained, {l} lost; McNemar's exact p = {mcnemar_exact(g, l):.2g}")
    print("\nGained: " + (", ".join(f"`{c}`" for c in pairs["gained"]) or "none"))
    print("\nLost: " + (", ".join(f"`{c}` ({o})" for c, o in pairs["lost"]) or "none"))
    if redrawn:
        print("\nDrawn differently (another scenario hash): " + ", ".join(f"`{c}`" for c in redrawn))
    if unpaired:
        print("\nNot in BEFORE: " + ", ".join(f"`{c}`" for c in unpaired))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv)
