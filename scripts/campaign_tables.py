#!/usr/bin/env python3
"""The README's tables of a finished campaign folder (`testbed campaign ... --out DIR`).

Reads DIR/summary.json and DIR/runs.csv (and, for --failures, each failed run's cycles.csv,
trajectory.csv and actors.csv) and prints Markdown, stamped with the revisions the runs were made
at (summary.json's git_revisions) and the campaign's timing.

  scripts/campaign_tables.py DIR                  per configuration, and the paired comparison
  scripts/campaign_tables.py DIR --families       per family (the random draws' own rows)
  scripts/campaign_tables.py DIR --failures       every run that did not end as expected, with
                                                  what was measured at its last failure streak
  scripts/campaign_tables.py DIR --classes        the family draws that did not end as expected,
                                                  counted per family by what was measured (below)

Classes (--classes), from measured facts only: the outcome; for `planner_failure`, whether an
oncoming vehicle was within 100 m ahead in the first cycle of the final streak of failed cycles
(issue 8 class 6, oncoming traffic while passing, is the suspect then; without one, the corridor
geometry is); for `stuck`, the stop reason the run ended with (a corridor block in a passable
draw, a turn tighter than the car, the route's end, standing at full lock in a turn, or none: a
stall, class 1).

The facts listed per failed run are measured, not inferred: the simulated time, the planner's
status and message in the first cycle of the final streak of failed cycles (or the last cycle),
the travel limit then (`mt`, metres ahead of the rear axle, -1 for none), whether the start was
outside the corridor, and the distances of oncoming vehicles (heading within 48 degrees of the
opposite, ahead of the ego, within 100 m).
"""
import csv
import json
import math
import os
import sys


def pct(x):
    return "-" if x is None else f"{100.0 * x:.1f} %"


def stamp(s):
    revs = ", ".join(s.get("git_revisions", [])) or "unknown"
    timing = s.get("timing", "")
    if timing == "iteration_budget":
        timing += f" {s.get('iteration_budget')}"
    return f"*Campaign `{s.get('campaign')}`, {s['runs_finished']} of {s['runs_total']} runs, " \
           f"revision {revs}, timing {timing}. Made by `scripts/campaign_tables.py`.*"


def config_table(s):
    out = ["| configuration | runs | success rate [95 % Wilson] | outcomes | score | "
           "latency p50 / p99 / max ms | iterations p50 / max | <= 3 it | failed cycles |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name, c in s["configurations"].items():
        lo, hi = c["success_wilson95"]
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(c["outcomes"].items()))
        lat, it = c["latency_ms"], c["iterations"]
        out.append(f"| {name} | {c['finished']} | {pct(c['success_rate'])} [{pct(lo)}, {pct(hi)}] "
                   f"| {outcomes} | {c['score']:.3f} | {lat['p50']:.1f} / {lat['p99']:.1f} / "
                   f"{lat['max']:.1f} | {it['p50']:g} / {it['max']:g} | "
                   f"{pct(it['le3_share'])} | {pct(c['planner_failure_rate_per_cycle'])} |")
    return "\n".join(out)


def comparison_table(s):
    rows = s.get("comparisons", [])
    if not rows:
        return ""
    keys = list(rows[0].keys())
    out = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for r in rows:
        cells = []
        for k in keys:
            v = r[k]
            cells.append(f"{v:.3g}" if isinstance(v, float) else str(v))
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def family_table(s):
    out = ["| configuration | family | draws | success rate [95 % Wilson] | outcomes | score |",
           "|---|---|---|---|---|---|"]
    for name, c in s["configurations"].items():
        for fam, f in sorted(c.get("per_family", {}).items()):
            lo, hi = f["success_wilson95"]
            outcomes = ", ".join(f"{k} {v}" for k, v in sorted(f["outcomes"].items()))
            out.append(f"| {name} | {fam} | {f['finished']} | {pct(f['success_rate'])} "
                       f"[{pct(lo)}, {pct(hi)}] | {outcomes} | {f['score']:.3f} |")
    return "\n".join(out)


def last_streak(cycles):
    k = len(cycles) - 1
    while k > 0 and cycles[k - 1]["status"] not in ("optimal", "acceptable"):
        k -= 1
    return cycles[k] if cycles else None


def oncoming(folder, t0):
    traj = list(csv.reader(open(os.path.join(folder, "trajectory.csv"))))[1:]
    if not traj:
        return []
    ego = min(traj, key=lambda r: abs(float(r[0]) - t0))
    ex, ey, eh = float(ego[1]), float(ego[2]), float(ego[3])
    out = []
    for a in csv.DictReader(open(os.path.join(folder, "actors.csv"))):
        if a["kind"] != "traffic" or abs(float(a["t"]) - t0) > 0.051:
            continue
        dx, dy = float(a["x"]) - ex, float(a["y"]) - ey
        ahead = dx * math.cos(eh) + dy * math.sin(eh)
        dh = abs(math.remainder(float(a["theta"]) - eh, 2.0 * math.pi))
        if dh > math.radians(132) and ahead > 0.0 and math.hypot(dx, dy) < 100.0:
            out.append(round(math.hypot(dx, dy)))
    return sorted(out)


def failures(d):
    out = ["| run | outcome (expected) | at | status in the final streak | mt | start outside | "
           "oncoming ahead (m) |", "|---|---|---|---|---|---|---|"]
    for r in csv.DictReader(open(os.path.join(d, "runs.csv"))):
        if not r["outcome"] or r["outcome"] == r["expect"]:
            continue
        folder = os.path.join(d, r["folder"])
        t, status, mt, outside, onc = r["sim_time_s"], "", "", "", []
        cyc_file = os.path.join(folder, "cycles.csv")
        if os.path.isfile(cyc_file):
            c = last_streak(list(csv.DictReader(open(cyc_file))))
            if c is not None:
                # A crashed run's last line can be cut short: its missing cells are empty.
                c = {k: (v or "") for k, v in c.items()}
                t = c["t"]
                status = c["status"] + (": " + c["message"][:90] if c["message"] else "")
                mt, outside = c["max_travel"][:6], c["start_outside"]
                onc = oncoming(folder, float(c["t"])) if c["t"] else []
        reason = r["reason"].replace("|", "/")[:80]
        out.append(f"| `{r['id']}` | {r['outcome']} ({r['expect']}): {reason} | {t} s | "
                   f"{status.replace('|', '/')} | {mt} | {outside} | {onc} |")
    return "\n".join(out)


def failure_class(d, r):
    out = r["outcome"]
    if out == "planner_failure":
        c = None
        cyc_file = os.path.join(d, r["folder"], "cycles.csv")
        if os.path.isfile(cyc_file):
            c = last_streak(list(csv.DictReader(open(cyc_file))))
        near = c is not None and c.get("t") and oncoming(os.path.join(d, r["folder"]),
                                                         float(c["t"]))
        return "planner_failure, oncoming vehicle ahead" if near else \
            "planner_failure, no oncoming vehicle ahead"
    if out == "stuck":
        why = r["reason"]
        if "corridor blocked" in why:
            return "stuck at a corridor block"
        if "turn of radius" in why:
            return "stuck before a turn tighter than the car"
        if "at full lock" in why:
            return "stuck at full lock in a turn"
        if "end of the route" in why:
            return "stuck before the route's end"
        return "stuck, no stop reason (stall)"
    return out


def classes(d):
    counts, fams = {}, set()
    draws = {}
    for r in csv.DictReader(open(os.path.join(d, "runs.csv"))):
        if not r["family"] or not r["outcome"]:
            continue
        fams.add(r["family"])
        draws[r["family"]] = draws.get(r["family"], 0) + 1
        key = "expected outcome" if r["outcome"] == r["expect"] else failure_class(d, r)
        counts.setdefault(key, {}).setdefault(r["family"], []).append(r["scenario"])
    fams = sorted(fams)
    out = ["| class | " + " | ".join(fams) + " |", "|---|" + "---|" * len(fams)]
    order = sorted(counts, key=lambda k: (k != "expected outcome", k))
    for k in order:
        out.append(f"| {k} | " + " | ".join(
            f"{len(counts[k].get(f, []))} / {draws[f]}" for f in fams) + " |")
    return "\n".join(out)


def main(argv):
    d = argv[1]
    s = json.load(open(os.path.join(d, "summary.json")))
    print(stamp(s) + "\n")
    if "--failures" in argv:
        print(failures(d))
    elif "--classes" in argv:
        print(classes(d))
    elif "--families" in argv:
        print(family_table(s))
    else:
        print(config_table(s))
        comp = comparison_table(s)
        if comp:
            print("\nPaired comparison (same cases under two configurations; McNemar's exact test "
                  "on the discordant pairs):\n")
            print(comp)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv)
