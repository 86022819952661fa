#!/usr/bin/env python3
"""Writes the plain-XML sources (nodes, edges, traffic lights) of the synthetic maps.

Run by maps/build_maps.sh before netconvert. Coordinates in metres; curves are given as dense
edge shapes computed here, so netconvert keeps them exactly.
"""
import math
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)))


def write(name, nodes, edges, extra_edge_attrs=None):
    with open(os.path.join(OUT, name + ".nod.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<nodes>\n')
        for nid, x, y, typ in nodes:
            f.write(f'    <node id="{nid}" x="{x:.3f}" y="{y:.3f}" type="{typ}"/>\n')
        f.write("</nodes>\n")
    with open(os.path.join(OUT, name + ".edg.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<edges>\n')
        for e in edges:
            attrs = " ".join(f'{k}="{v}"' for k, v in e.items())
            f.write(f"    <edge {attrs}/>\n")
        f.write("</edges>\n")


def arc_path(start, heading, pieces, step=2.0):
    """Points of a path from start with pieces (length, curvature)."""
    x, y = start
    h = heading
    pts = [(x, y)]
    for length, k in pieces:
        n = max(1, int(math.ceil(length / step)))
        ds = length / n
        for _ in range(n):
            if abs(k) < 1e-12:
                x += ds * math.cos(h)
                y += ds * math.sin(h)
            else:
                h1 = h + k * ds
                x += (math.sin(h1) - math.sin(h)) / k
                y -= (math.cos(h1) - math.cos(h)) / k
                h = h1
            pts.append((x, y))
    return pts, h


def shape(pts):
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in pts)


def straight_2lane():
    nodes = [("A", 0, 0, "priority"), ("B", 200, 0, "priority"), ("C", 400, 0, "priority")]
    edges = [
        dict(id="E0", **{"from": "A"}, to="B", numLanes=2, speed=13.89, width=3.5),
        dict(id="E1", **{"from": "B"}, to="C", numLanes=2, speed=13.89, width=3.5),
    ]
    write("straight_2lane", nodes, edges)


def curvy():
    pi = math.pi
    pts, _ = arc_path((0.0, 0.0), 0.0, [(40, 0), (100 * pi / 3, 1 / 100), (50 * pi / 2, -1 / 50),
                                        (20, 0), (25 * pi / 2, 1 / 25), (25 * pi / 2, -1 / 25),
                                        (60, 0)])
    a, b = pts[0], pts[-1]
    nodes = [("in", -60, 0, "priority"), ("a", a[0], a[1], "priority"),
             ("b", b[0], b[1], "priority"), ("out", b[0] + 60 * 1.0, b[1], "priority")]
    # the last piece is straight along the final heading
    h_end = math.atan2(pts[-1][1] - pts[-2][1], pts[-1][0] - pts[-2][0])
    nodes[3] = ("out", b[0] + 60 * math.cos(h_end), b[1] + 60 * math.sin(h_end), "priority")
    common = dict(numLanes=1, speed=13.89, width=3.5)
    edges = [
        dict(id="approach", **{"from": "in"}, to="a", **common),
        dict(id="-approach", **{"from": "a"}, to="in", **common),
        dict(id="curves", **{"from": "a"}, to="b", shape=shape(pts), **common),
        dict(id="-curves", **{"from": "b"}, to="a", shape=shape(list(reversed(pts))), **common),
        dict(id="exit", **{"from": "b"}, to="out", **common),
        dict(id="-exit", **{"from": "out"}, to="b", **common),
    ]
    write("curvy", nodes, edges)


def urban_grid():
    # 3 x 3 junctions, 100 m blocks, one lane each way, plus stubs to the outside.
    nodes, edges = [], []
    kind = {(1, 1): "traffic_light", (0, 1): "traffic_light", (2, 1): "priority",
            (1, 0): "right_before_left", (1, 2): "right_before_left"}
    for i in range(3):
        for j in range(3):
            nodes.append((f"J{i}{j}", 100 * i, 100 * j, kind.get((i, j), "priority")))
    common = dict(numLanes=1, speed=13.89, width=3.5)
    def link(a, b):
        edges.append(dict(id=f"{a}to{b}", **{"from": a}, to=b, **common))
        edges.append(dict(id=f"{b}to{a}", **{"from": b}, to=a, **common))
    for i in range(3):
        for j in range(3):
            if i < 2:
                link(f"J{i}{j}", f"J{i+1}{j}")
            if j < 2:
                link(f"J{i}{j}", f"J{i}{j+1}")
    # stubs west and east of the middle row
    nodes += [("W", -80, 100, "priority"), ("E", 280, 100, "priority")]
    link("W", "J01")
    link("J21", "E")
    write("urban_grid", nodes, edges)


def narrow_street():
    nodes = [("A", 0, 0, "priority"), ("B", 150, 0, "priority"), ("C", 300, 0, "priority")]
    # One-way, one lane 7.2 m wide: 3.4 m to drive between two 1.9 m parking strips.
    common = dict(numLanes=1, speed=8.33, width=7.2)
    edges = [dict(id="S0", **{"from": "A"}, to="B", **common),
             dict(id="S1", **{"from": "B"}, to="C", **common)]
    write("narrow_street", nodes, edges)


def hairpin():
    pi = math.pi
    pts, _ = arc_path((0.0, 0.0), 0.0, [(12 * pi, 1 / 12)], step=1.0)
    nodes = [("s", -80, 0, "priority"), ("h0", 0, 0, "priority"),
             ("h1", pts[-1][0], pts[-1][1], "priority"), ("e", -80, pts[-1][1], "priority")]
    common = dict(numLanes=1, speed=11.11, width=3.5)
    edges = [
        dict(id="up", **{"from": "s"}, to="h0", **common),
        dict(id="-up", **{"from": "h0"}, to="s", **common),
        dict(id="bend", **{"from": "h0"}, to="h1", shape=shape(pts), **common),
        dict(id="-bend", **{"from": "h1"}, to="h0", shape=shape(list(reversed(pts))), **common),
        dict(id="down", **{"from": "h1"}, to="e", **common),
        dict(id="-down", **{"from": "e"}, to="h1", **common),
    ]
    write("hairpin", nodes, edges)


def arterial():
    nodes = [("W", 0, 0, "priority"), ("X", 400, 0, "traffic_light"), ("E", 800, 0, "priority"),
             ("N", 400, 150, "priority"), ("S", 400, -150, "priority")]
    main = dict(numLanes=3, speed=16.67, width=3.5)
    side = dict(numLanes=1, speed=13.89, width=3.5)
    edges = [
        dict(id="A0", **{"from": "W"}, to="X", **main), dict(id="-A0", **{"from": "X"}, to="W", **main),
        dict(id="A1", **{"from": "X"}, to="E", **main), dict(id="-A1", **{"from": "E"}, to="X", **main),
        dict(id="SN0", **{"from": "S"}, to="X", **side), dict(id="-SN0", **{"from": "X"}, to="S", **side),
        dict(id="SN1", **{"from": "X"}, to="N", **side), dict(id="-SN1", **{"from": "N"}, to="X", **side),
    ]
    write("arterial", nodes, edges)


if __name__ == "__main__":
    straight_2lane()
    curvy()
    urban_grid()
    narrow_street()
    hairpin()
    arterial()
