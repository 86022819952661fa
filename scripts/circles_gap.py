#!/usr/bin/env python3
"""The smallest gap beside a parked car that the planner passes, per number of collision circles
(SolverOptions::num_circles, issue 8 class 7).

The problem (the one of tests/planner/test_circles.cpp): a straight road between curbs at
y = +-2 m, the ego at the start at 6 m/s (target 6 m/s, 6 s horizon), a car parked at the right
curb from s = 20 to 25 m leaving `gap` to the left curb, the corridor 0.2 m off the car (its
width there: gap - 0.2 m). A gap counts as passed when the planner returns an optimal (or
acceptable) plan whose rear bumper is past the parked car at the end of the horizon and whose
footprint (the car's rectangle, checked here at every state and 10 poses between) never
overlaps the parked car or crosses the curbs. Bisects the gap in [lo, hi] to `tol` for each
circle count, cold solves without a time cutoff (iterations do not depend on the machine).

Usage: scripts/circles_gap.py [--bench build/sim/planner_bench] [--circles 2,4,6] [--out DIR]
Prints a markdown table (and writes DIR/circles_gap.md and DIR/gap_runs.csv).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import tempfile

CURB, S0, S1, MARGIN, LENGTH = 2.0, 20.0, 25.0, 0.2, 100.0
VEHICLE = {"length": 4.9, "width": 1.9, "wheelbase": 3.0, "rear_overhang": 0.9}


def offset(profile, step=1.0):
    """Points of a boundary along the x axis from (s, lateral) breakpoints, every `step` metres
    between them (as planner::offset_polyline on a straight reference)."""
    out = []
    for (s0, l0), (s1, l1) in zip(profile, profile[1:]):
        out.append([s0, l0])
        if s1 - s0 > step:
            pieces = math.ceil((s1 - s0) / step)
            for q in range(1, pieces):
                f = q / pieces
                out.append([s0 + f * (s1 - s0), l0 + f * (l1 - l0)])
    out.append(list(profile[-1]))
    return out


def problem(gap, circles):
    top = CURB - gap
    ref = [[0.5 * i, 0.0] for i in range(int(LENGTH / 0.5) + 1)]
    right = [(0.0, -CURB), (S0 - MARGIN, -CURB), (S0 - MARGIN, top + MARGIN),
             (S1 + MARGIN, top + MARGIN), (S1 + MARGIN, -CURB), (LENGTH, -CURB)]
    return {
        "name": "gap", "dt": 0.1, "horizon": 6.0,
        "start": {"x": 0.0, "y": 0.0, "theta": 0.0, "kappa": 0.0, "v": 6.0, "a": 0.0},
        "target_speed": 6.0, "vehicle": VEHICLE, "reference": ref,
        "left": offset([(0.0, CURB), (LENGTH, CURB)]), "right": offset(right),
        "reference_id": "ref", "num_circles": circles,
    }


def footprint(x, y, th):
    c, s = math.cos(th), math.sin(th)
    ro, L, hw = VEHICLE["rear_overhang"], VEHICLE["length"], 0.5 * VEHICLE["width"]
    body = [(-ro, -hw), (-ro, hw), (L - ro, hw), (L - ro, -hw)]
    return [(x + bx * c - by * s, y + bx * s + by * c) for bx, by in body]


def overlap(a, b):
    """Separating axis test of two convex quadrilaterals."""
    for poly in (a, b):
        for (px, py), (qx, qy) in zip(poly, poly[1:] + poly[:1]):
            nx, ny = qy - py, px - qx
            pa = [nx * u + ny * v for u, v in a]
            pb = [nx * u + ny * v for u, v in b]
            if max(pa) < min(pb) or max(pb) < min(pa):
                return False
    return True


def passes(traj, gap):
    parked = [(S0, -CURB - 1.0), (S1, -CURB - 1.0), (S1, CURB - gap), (S0, CURB - gap)]
    for a, b in zip(traj, traj[1:]):
        for q in range(10):
            u = q / 10.0
            car = footprint(*(a[k] + u * (b[k] - a[k]) for k in range(3)))
            if overlap(car, parked) or max(p[1] for p in car) > CURB + 1e-6:
                return False, "collides"
    x, _, th = traj[-1]
    if x - VEHICLE["rear_overhang"] * math.cos(th) <= S1:
        return False, "not past"
    return True, "passes"


def solve(bench, gap, circles, tmp):
    path = os.path.join(tmp, f"gap_{circles}_{gap:.4f}.json")
    with open(path, "w") as f:
        json.dump(problem(gap, circles), f)
    out = os.path.join(tmp, f"out_{circles}_{gap:.4f}")
    subprocess.run([bench, "--problem", path, "--out", out, "--budget-ms", "0"],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "gap", "result.json")) as f:
        res = json.load(f)
    traj = []
    with open(os.path.join(out, "gap", "trajectory.csv")) as f:
        for row in csv.DictReader(f):
            traj.append((float(row["x"]), float(row["y"]), float(row["theta"])))
    ok = res["status"] in ("optimal", "acceptable") and len(traj) > 1
    verdict = "status " + res["status"]
    if ok:
        ok, verdict = passes(traj, gap)
    return ok, verdict, res


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", default="build/sim/planner_bench")
    ap.add_argument("--circles", default="2,4,6")
    ap.add_argument("--lo", type=float, default=2.0)
    ap.add_argument("--hi", type=float, default=3.6)
    ap.add_argument("--tol", type=float, default=0.005)
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    rows, runs = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in [int(c) for c in a.circles.split(",")]:
            lo, hi = a.lo, a.hi
            ok_hi, why, res_hi = solve(a.bench, hi, k, tmp)
            runs.append((k, hi, ok_hi, why, res_hi["iterations"]))
            if not ok_hi:
                raise SystemExit(f"{k} circles: gap {hi} m not passed ({why})")
            while hi - lo > a.tol:
                mid = 0.5 * (lo + hi)
                ok, why, res = solve(a.bench, mid, k, tmp)
                runs.append((k, mid, ok, why, res["iterations"]))
                if ok:
                    hi, res_hi = mid, res
                else:
                    lo = mid
            # Why the narrowest failing gap failed.
            _, why_lo, res_lo = solve(a.bench, lo, k, tmp)
            rows.append((k, hi, lo, res_hi["iterations"], why_lo, res_lo["iterations"]))
    diam = {2: 2 * math.hypot(1.0, 0.95)}
    for k in range(3, 9):
        diam[k] = 2 * math.hypot(VEHICLE["length"] / (2 * k), 0.5 * VEHICLE["width"])
    lines = ["| circles | circles' width m | smallest gap passed m (corridor m) | iterations there "
             "| largest gap not passed m: result, iterations |", "|---|---|---|---|---|"]
    for k, hi, lo, it_hi, why_lo, it_lo in rows:
        lines.append(f"| {k} | {diam.get(k, float('nan')):.3f} | {hi:.3f} ({hi - MARGIN:.3f}) "
                     f"| {it_hi} | {lo:.3f}: {why_lo}, {it_lo} |")
    table = "\n".join(lines)
    print(table)
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        with open(os.path.join(a.out, "circles_gap.md"), "w") as f:
            f.write(table + "\n")
        with open(os.path.join(a.out, "gap_runs.csv"), "w") as f:
            f.write("circles,gap_m,passed,verdict,iterations\n")
            for k, g, ok, why, it in runs:
                f.write(f"{k},{g:.4f},{int(ok)},{why},{it}\n")


if __name__ == "__main__":
    main()
