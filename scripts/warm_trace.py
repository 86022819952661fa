#!/usr/bin/env python3
"""Where a warm cycle's Ipopt iterations go, from planner_bench --replay ... --trace.

Usage: scripts/warm_trace.py BENCH_OUT [CONFIG]   (CONFIG: default)
Reads BENCH_OUT/replay/<run>/trace_<CONFIG>.csv and cycles_<CONFIG>.csv; over the warm cycles
(warm_offered = 1) of all runs prints Markdown tables:
1. per iteration 0..5: cycles still running, Ipopt's scaled overall error (p50, p90), which
   measure is the largest while above tol (dual infeasibility, constraint violation,
   complementarity), and the share of full primal steps (alpha_pr = 1);
2. where the largest dual infeasibility sits (states 1-5, 6 to n-6, the last 5; which variable)
   at iterations 0..3 of the cycles where it is the largest measure;
3. mu at the first and last iteration, how far Ipopt moved the offered x (x_push);
4. the share of cycles that would have ended within 3 iterations at a looser tol (the first
   iteration whose error is below it, the constraint violation below 1e-5).
"""
import collections
import csv
import glob
import sys

VARS = ["x", "y", "theta", "kappa", "v", "a", "j", "dkappa"]
MEASURES = ["dual_inf", "constr_viol", "compl_inf"]


def load(out, cfg):
    cycles = []
    for d in sorted(glob.glob(f"{out}/replay/*")):
        with open(f"{d}/cycles_{cfg}.csv") as f:
            warm = {r["cycle"] for r in csv.DictReader(f) if r["warm_offered"] == "1"}
        tr = collections.defaultdict(list)
        with open(f"{d}/trace_{cfg}.csv") as f:
            for r in csv.DictReader(f):
                if r["cycle"] in warm:
                    tr[r["cycle"]].append({k: float(v) for k, v in r.items()})
        cycles += list(tr.values())
    return cycles


def largest(r):
    return max(MEASURES, key=lambda m: r[m])


def main():
    out = sys.argv[1]
    cfg = sys.argv[2] if len(sys.argv) > 2 else "default"
    tol = 1e-5
    cycles = load(out, cfg)
    n_states = 61
    print(f"{len(cycles)} warm cycles with a trace ({out}, config {cfg})\n")
    print("| iteration | cycles reaching it | overall error p50 | p90 | largest measure above "
          "tol: dual / primal / complementarity | full primal steps |")
    print("|---|---|---|---|---|---|")
    for k in range(6):
        rows = [t[k] for t in cycles if len(t) > k]
        err = sorted(r["nlp_error"] for r in rows)
        dom = collections.Counter(largest(r) for r in rows if r["nlp_error"] > tol)
        nd = sum(dom.values()) or 1
        full = [r["alpha_pr"] == 1.0 for r in rows] if k > 0 else []
        fs = f"{100 * sum(full) / len(full):.0f} %" if full else "-"
        print(f"| {k} | {len(rows)} | {err[len(err) // 2]:.2g} | {err[int(0.9 * len(err))]:.2g} | "
              + " / ".join(f"{100 * dom[m] / nd:.0f}" for m in MEASURES) + f" % | {fs} |")
    print("\n| iteration | cycles with dual infeasibility largest | in states 1-5 / 6..n-6 / "
          "last 5 | variables (most often first) |")
    print("|---|---|---|---|")
    for k in range(4):
        where, var, n = collections.Counter(), collections.Counter(), 0
        for t in cycles:
            if len(t) <= k or t[k]["nlp_error"] <= tol or largest(t[k]) != "dual_inf":
                continue
            at = int(t[k]["dual_inf_at"])
            if at < 0:
                continue
            state = at // 8 + 1
            where["first" if state <= 5 else "last" if state >= n_states - 5 else "mid"] += 1
            var[VARS[at % 8]] += 1
            n += 1
        nn = n or 1
        print(f"| {k} | {n} | {100 * where['first'] / nn:.0f} / {100 * where['mid'] / nn:.0f} / "
              f"{100 * where['last'] / nn:.0f} % | "
              + ", ".join(f"{v} {100 * c / nn:.0f} %" for v, c in var.most_common(4)) + " |")
    mu0 = collections.Counter(f"{t[0]['mu']:g}" for t in cycles)
    mu1 = collections.Counter(f"{t[-1]['mu']:g}" for t in cycles)
    push = max(t[0]["x_push"] for t in cycles)
    print(f"\nmu at iteration 0: {dict(mu0.most_common(3))}; at the last: "
          f"{dict(mu1.most_common(3))}; largest move of the offered x by Ipopt's push: {push:g}\n")
    print("| tol | share of warm cycles within 3 iterations |")
    print("|---|---|")
    for thr in [1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 1e-2]:
        ok = 0
        for t in cycles:
            k = next((int(r["iter"]) for r in t if r["nlp_error"] <= thr
                      and r["constr_viol"] <= 1e-5), 99)
            ok += k <= 3
        print(f"| {thr:g} | {100 * ok / len(cycles):.1f} % |")


if __name__ == "__main__":
    main()
