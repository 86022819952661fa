#!/usr/bin/env python3
"""Splits the time of planner solves into parts from a call-graph perf profile: reads
`perf report --children --sort sym -q -g none` (stdin; inclusive shares per function) and prints
each part as a share of the Ipopt solve and, given the measured time per iteration (argument,
ms, from planner_bench's summary.csv), as ms per iteration. Used by scripts/profile_solve.sh.

Parts: our LDL^T through Ipopt's MA27 interface (analysis, factorization, solves with
refinement), our
callbacks (IpoptAdapter::eval_*, intermediate_callback; the projections inside them shown
separately), allocation (malloc/free/new/delete, self time, mostly Ipopt's vectors) and Ipopt's
own code (the rest of the solve: its vector algebra, compound KKT products, line search)."""
import re
import sys

ms_per_iter = float(sys.argv[1]) if len(sys.argv) > 1 else float("nan")
incl = {}
for line in sys.stdin:
    m = re.match(r"\s*([0-9.]+)%\s+([0-9.]+)%\s+\[.\]\s+(.*?)\s*$", line)
    if not m:
        continue
    sym = m.group(3)
    incl.setdefault(sym, [0.0, 0.0])
    incl[sym][0] = max(incl[sym][0], float(m.group(1)))
    incl[sym][1] += float(m.group(2))


def inc(pattern):
    return sum(v[0] for s, v in incl.items() if re.search(pattern, s))


def self_of(pattern):
    return sum(v[1] for s, v in incl.items() if re.search(pattern, s))


plan = inc(r"^planner::Planner::plan$")
# OptimizeTNLP (cold) and ReOptimizeTNLP (warm) both run the algorithm through call_optimize.
solve = max(inc(r"^Ipopt::IpoptApplication::call_optimize$"), 1e-9)
parts = [
    ("LDL analysis (AMD ordering, symbolic)",
     inc(r"^Ipopt::Ma27TSolverInterface::SymbolicFactorization$")),
    ("LDL factorization", inc(r"^Ipopt::Ma27TSolverInterface::Factorization$")),
    ("LDL solves + refinement", inc(r"^Ipopt::Ma27TSolverInterface::Backsolve$")),
    ("callbacks: constraints (eval_g)", inc(r"IpoptAdapter::eval_g$")),
    ("callbacks: Hessian (eval_h)", inc(r"IpoptAdapter::eval_h$")),
    ("callbacks: Jacobian (eval_jac_g)", inc(r"IpoptAdapter::eval_jac_g$")),
    ("callbacks: objective, gradient (eval_f, eval_grad_f)",
     inc(r"IpoptAdapter::eval_f$") + inc(r"IpoptAdapter::eval_grad_f$")),
    ("callbacks: best feasible iterate (intermediate_callback)",
     inc(r"IpoptAdapter::intermediate_callback$")),
    ("allocation (malloc, free; self)",
     self_of(r"^(_int_malloc|_int_free|malloc|cfree@.*|__GI___libc_malloc|__GI___libc_free|"
             r"malloc_consolidate|operator new|operator delete|sysmalloc|unlink_chunk.*)")),
]
ipopt_own = solve - sum(p for _, p in parts)
parts.append(("Ipopt's own code (vectors, KKT products, line search)", ipopt_own))
print(f"# Planner::plan {plan:.1f} % of the samples, of which Ipopt's solve {solve:.1f} %; "
      f"shares below are of the solve; time per iteration {ms_per_iter:.3f} ms")
print("| part | share of the solve | ms per iteration |")
print("|---|---|---|")
for name, p in parts:
    print(f"| {name} | {100 * p / solve:.1f} % | {ms_per_iter * p / solve:.3f} |")
proj = inc(r"planner::Evaluation::update$")
print(f"| (of the callbacks: projections, Evaluation::update) | {100 * proj / solve:.1f} % | "
      f"{ms_per_iter * proj / solve:.3f} |")
