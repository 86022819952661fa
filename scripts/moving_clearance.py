#!/usr/bin/env python3
"""How far a solved trajectory keeps its collision circles from a problem file's predicted boxes
(moving_obstacles): per obstacle the smallest clearance (negative: inside) and its state. Used to
tell an infeasible moving-obstacle problem from a solver failure: solve the problem with
`moving_obstacles: []` (planner_bench --problem FILE --budget-ms 0 --out DIR) and measure that
plan against the original's boxes. Usage: scripts/moving_clearance.py PROBLEM.json TRAJECTORY.csv"""
import csv, json, math, sys


def box_distance(px, py, box):
    x, y, h, length, width = box
    c, s = math.cos(h), math.sin(h)
    u, w = (px - x) * c + (py - y) * s, -(px - x) * s + (py - y) * c
    ex, ey = abs(u) - length / 2, abs(w) - width / 2
    if ex <= 0 and ey <= 0:
        return max(ex, ey)
    return math.hypot(max(ex, 0.0), max(ey, 0.0))


problem = json.load(open(sys.argv[1]))
states = list(csv.DictReader(open(sys.argv[2])))[: problem['n']]
offsets, radius = problem['circle_offsets'], problem['circle_radius']
for o in problem['moving_obstacles']:
    worst = (math.inf, 0)
    for k, st in enumerate(states):
        x, y, h = float(st['x']), float(st['y']), float(st['theta'])
        for off in offsets:
            d = box_distance(x + off * math.cos(h), y + off * math.sin(h), o['boxes'][k]) - radius
            worst = min(worst, (d, k))
    print(f"{o['id']}: smallest clearance {worst[0]:.2f} m at state {worst[1]} "
          f"(t = {worst[1] * problem['dt']:.1f} s)")
