#!/usr/bin/env python3
"""Can the car take a bend at all inside a planning problem's corridor?

Searches the simple family of forward paths a driver uses at a sharp bend: straight at a
lateral offset d from the problem's reference line, a clothoid in at the car's curvature rate
(dkappa_max / v per metre), an arc at kf * kappa_max, a clothoid out, straight on. Each path is
checked against the corridor (the problem file's left and right sides, before the planner's
corner smoothing, which only takes room away) with the collision circles (default), or with the
car's exact rectangle (--rect), or with the circles shrunk by --shrink metres (how much more room
the bend would need). Reports the best path: whether it gets through (reaches the edge of the
search grid, 12 m around the bend) and its least clearance.

Usage (a problem file from `testbed run X.yaml --out DIR --iteration-budget 60 --dump-cycle N`):
  scripts/bend_feasibility.py DIR/problems/cycle_N.json --bend X Y --turn -1 --back 8
(--turn: +1 a left bend, -1 a right bend; --back: the search starts this far before the bend
along the reference). Pure Python (no numpy); about 15 s per call on an idle core.
"""
import argparse
import json
import math


def points(a):
    return [(q[0], q[1]) if isinstance(q, list) else (q["x"], q["y"]) for q in a]


def nearest(pt, segs):
    best = 1e9
    for (ax, ay), (bx, by) in segs:
        dx, dy = bx - ax, by - ay
        l2 = dx * dx + dy * dy
        t = 0.0 if l2 == 0 else max(0.0, min(1.0, ((pt[0] - ax) * dx + (pt[1] - ay) * dy) / l2))
        best = min(best, math.hypot(pt[0] - ax - t * dx, pt[1] - ay - t * dy))
    return best


def inside(pt, poly):
    x, y = pt
    c = False
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % len(poly)]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


class Clearance:
    """Signed distance to the corridor's sides on a 0.1 m grid, bilinear in between."""

    def __init__(self, left, right, cx, cy, half=12.0, step=0.1):
        self.cx, self.cy, self.half, self.step = cx, cy, half, step
        self.n = int(2 * half / step) + 1
        near = lambda p: min(abs(p[0] - cx), abs(p[1] - cy)) < half + 3
        segs = [(s[i], s[i + 1]) for s in (left, right) for i in range(len(s) - 1)
                if near(s[i]) or near(s[i + 1])]
        poly = left + right[::-1]
        self.g = [[0.0] * self.n for _ in range(self.n)]
        for i in range(self.n):
            for j in range(self.n):
                q = (cx - half + i * step, cy - half + j * step)
                d = nearest(q, segs)
                self.g[i][j] = d if inside(q, poly) else -d

    def at(self, x, y):
        u, v = (x - self.cx + self.half) / self.step, (y - self.cy + self.half) / self.step
        if not (0 <= u < self.n - 1 and 0 <= v < self.n - 1):
            return None
        i, j = int(u), int(v)
        a, b = u - i, v - j
        g = self.g
        return (g[i][j] * (1 - a) * (1 - b) + g[i + 1][j] * a * (1 - b) + g[i][j + 1] * (1 - a) * b
                + g[i + 1][j + 1] * a * b)


def body_points(p, args):
    """(forward offset, lateral offset, radius) of what must stay inside, from the rear axle."""
    if args.rect:
        rear, length, hw = p["vehicle"]["rear_overhang"], p["length"], 0.5 * p["width"]
        pts = [(-rear + length * k / 49, s * hw, 0.0) for k in range(50) for s in (1, -1)]
        pts += [(x, -hw + 2 * hw * k / 19, 0.0) for k in range(1, 19) for x in (-rear, length - rear)]
        return pts
    return [(o, 0.0, p["circle_radius"] - args.shrink) for o in p["circle_offsets"]]


def drive(start, v, s1, hold, kf, turn, p, body, clr, step=0.1):
    """Least clearance along one path and how far it got; out=True if it left the grid inside."""
    kmax = kf * p["kappa_max"]
    rate = p["dkappa_max"] / v
    ramp = kmax / rate
    x, y, th = start
    s, worst = 0.0, 9.0
    while True:
        if s < s1:
            k = 0.0
        elif s < s1 + ramp:
            k = turn * rate * (s - s1)
        elif s < s1 + ramp + hold:
            k = turn * kmax
        elif s < s1 + 2 * ramp + hold:
            k = turn * (kmax - rate * (s - s1 - ramp - hold))
        else:
            k = 0.0
        x, y, th, s = x + step * math.cos(th), y + step * math.sin(th), th + step * k, s + step
        for o, lat, r in body:
            c = clr.at(x + o * math.cos(th) - lat * math.sin(th), y + o * math.sin(th) + lat * math.cos(th))
            if c is None:
                return worst, s, True
            worst = min(worst, c - r)
        if worst < -0.02:
            return worst, s, False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("problem")
    ap.add_argument("--bend", nargs=2, type=float, required=True, metavar=("X", "Y"))
    ap.add_argument("--turn", type=float, required=True, help="+1 left, -1 right")
    ap.add_argument("--back", type=float, default=8.0)
    ap.add_argument("--rect", action="store_true", help="the exact rectangle, not the circles")
    ap.add_argument("--arcs", nargs="+", type=float, default=[1.0],
                    help="arcs at these fractions of kappa_max (default: full lock)")
    ap.add_argument("--shrink", type=float, default=0.0, help="circles this much smaller [m]")
    args = ap.parse_args()
    p = json.load(open(args.problem))
    ref = points(p["reference"])
    cx, cy = args.bend
    clr = Clearance(points(p["left"]), points(p["right"]), cx, cy)
    k = min(range(len(ref)), key=lambda i: math.dist(ref[i], (cx, cy)))
    s = 0.0
    while k > 0 and s < args.back:
        s += math.dist(ref[k], ref[k - 1])
        k -= 1
    (x0, y0), (x1, y1) = ref[k], ref[k + 1]
    th0 = math.atan2(y1 - y0, x1 - x0)
    body = body_points(p, args)
    best = None
    for kf in args.arcs:
        for v in (0.5, 1.0, 2.0, 3.0):
            for d in [i * 0.05 for i in range(-12, 13)]:
                start = (x0 - d * math.sin(th0), y0 + d * math.cos(th0), th0)
                for s1 in [i * 0.25 for i in range(int(args.back * 4) + 8)]:
                    for hold in [i * 0.5 for i in range(14)]:
                        w, got, out = drive(start, v, s1, hold, kf, args.turn, p, body, clr)
                        key = (out, w if out else got)
                        if best is None or key > best[0]:
                            best = (key, w, got, v, d, s1, hold, kf)
    (through, _), w, got, v, d, s1, hold, kf = best
    print(f"{'through' if through else 'blocked'}: least clearance {w:.3f} m after {got:.1f} m "
          f"(v {v} m/s, offset {d:+.2f} m, turn-in {s1} m, arc {hold} m at {kf} kappa_max)")


if __name__ == "__main__":
    main()
