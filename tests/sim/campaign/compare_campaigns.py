#!/usr/bin/env python3
"""Compares two campaign folders as the merge promise says: runs.csv and summary.json equal
except for the figures that measure wall time. Exit 0 if equal, 1 with the differences."""
import csv
import json
import sys

WALL = {"latency_ms", "deadline_misses", "disk_bytes_per_run_mean", "latency_ratio_b_over_a_p50"}


def rows(d):
    with open(f"{d}/runs.csv", newline="") as f:
        r = list(csv.reader(f))
    keep = [i for i, h in enumerate(r[0]) if "latency" not in h]
    return [[row[i] for i in keep] for row in r]


def strip(j):
    if isinstance(j, dict):
        return {k: strip(v) for k, v in j.items() if k not in WALL}
    if isinstance(j, list):
        return [strip(v) for v in j]
    return j


def main(a, b):
    bad = []
    ra, rb = rows(a), rows(b)
    if ra != rb:
        bad.append(f"runs.csv differ: {len(ra)} vs {len(rb)} rows")
        for x, y in zip(ra, rb):
            if x != y:
                bad.append(f"  {x}\n  {y}")
                break
    sa = strip(json.load(open(f"{a}/summary.json")))
    sb = strip(json.load(open(f"{b}/summary.json")))
    if sa != sb:
        bad.append("summary.json differ (beyond wall times)")
    if len(ra) < 2:
        bad.append("no runs")
    print("\n".join(bad) if bad else f"equal: {len(ra) - 1} runs")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
