#!/usr/bin/env python3
"""The README's benchmark tables from one main-job result folder (scripts/bench.sh).

Reads DIR/planner_bench/{summary.csv,meta.json}, DIR/replay/{summary.csv,meta.json} and
DIR/runs/*/summary.json and writes DIR/tables.md, every table stamped with the git revision it
was measured at. Usage: scripts/bench_tables.py [DIR]   (default results/latest)
"""
import csv
import json
import os
import statistics
import sys


def load(dirname):
    with open(os.path.join(dirname, "summary.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(dirname, "meta.json")) as f:
        meta = json.load(f)
    return {(r["problem"], r["config"], r["mode"]): r for r in rows}, meta


def num(r, key, prec=2):
    v = r.get(key, "") if r else ""
    return f"{float(v):.{prec}f}" if v not in ("", None) else "-"


def pct(r, key):
    v = r.get(key, "") if r else ""
    return f"{100 * float(v):.0f} %" if v not in ("", None) else "-"


# What else ran on the machine (BENCH_LOAD, e.g. "on a machine shared by 4 agents"); not recorded
# by default.
LOAD = (" " + os.environ["BENCH_LOAD"]) if os.environ.get("BENCH_LOAD") else ""


def stamp(meta, what):
    budget = meta.get("budget_ms", 50.0)
    # null (0 before the budget became optional): no cutoff
    cut = "no wall-clock cutoff" if budget in (None, 0) else f"{budget:g} ms cutoff"
    runs = (f", {meta['cold_runs']} cold runs and {meta['warm_cycles']} self-replay cycles per "
            f"problem" if "cold_runs" in meta else "")
    return (f"*{what}: revision {meta['git_revision']}, {meta['cpu']}, {meta['hardware_threads']} "
            f"threads, {meta['compiler']} {meta['build_type']}, Ipopt {meta['ipopt_version']}, "
            f"{cut}{runs}; medians of one run{LOAD} (times vary between runs on a shared machine; "
            f"iterations are deterministic). Made by `scripts/bench.sh` and "
            f"`scripts/bench_tables.py`.*\n")


def builtin_table(s, meta, problems):
    out = ["| problem | cold it | cold ms p50 (prep / guess / Ipopt) | ms per it | projections ms "
           "per cold solve | self-replay it p50 / max | self-replay ≤ 3 it | self-replay ms p50 / "
           "p99 | eval share cold / self-replay |", "|---|---|---|---|---|---|---|---|---|"]
    for p in problems:
        c, w = s.get((p, "default", "cold")), s.get((p, "default", "self_replay"))
        if c is None:
            continue
        if w is None or w["runs"] == "0":
            out.append(f"| {p} | {num(c, 'iter_p50', 0)} | {num(c, 'ms_p50')} | | | | | | |")
            continue
        out.append(
            f"| {p} | {num(c, 'iter_p50', 0)} | {num(c, 'ms_p50')} ({num(c, 'prep_ms_p50')} / "
            f"{num(c, 'guess_ms_p50')} / {num(c, 'solve_ms_p50')}) | {num(c, 'ms_per_iter_p50', 3)} "
            f"| {num(c, 'proj_ms_p50')} | {num(w, 'iter_p50', 0)} / {num(w, 'iter_max', 0)} | "
            f"{pct(w, 'le3_share')} | {num(w, 'ms_p50')} / {num(w, 'ms_p99')} | "
            f"{num(c, 'eval_share')} / {num(w, 'eval_share')} |")
    return "\n".join(out) + "\n\n" + stamp(meta, "Built-in problems")


def ablation_table(s, meta, problems, configs):
    out = ["| config | cold it (ratio to default, median over problems) | cold ms p50 ratio "
           "(median, range) | self-replay ms p50 ratio (median, range) | self-replay ≤ 3 it "
           "(all cycles) | problems solved cold |", "|---|---|---|---|---|---|"]
    for cfg in configs:
        it, cms, wms, le3, n_le3, solved, total = [], [], [], 0.0, 0, 0, 0
        for p in problems:
            c0, c = s.get((p, "default", "cold")), s.get((p, cfg, "cold"))
            w0, w = s.get((p, "default", "self_replay")), s.get((p, cfg, "self_replay"))
            if c is None or c0 is None or p == "infeasible_narrow":
                continue
            total += 1
            solved += float(c["success"] or 0) == 1.0
            if float(c0["iter_p50"] or 0) > 0:
                it.append(float(c["iter_p50"]) / float(c0["iter_p50"]))
            cms.append(float(c["ms_p50"]) / float(c0["ms_p50"]))
            if w and w0 and w["runs"] != "0" and w["ms_p50"]:
                wms.append(float(w["ms_p50"]) / float(w0["ms_p50"]))
                le3 += float(w["le3_share"]) * int(w["runs"])
                n_le3 += int(w["runs"])

        def med(v):
            return f"{statistics.median(v):.2f} ({min(v):.2f}-{max(v):.2f})" if v else "-"

        out.append(f"| {cfg} | {statistics.median(it):.2f} | {med(cms)} | {med(wms)} | "
                   f"{100 * le3 / max(n_le3, 1):.0f} % | {solved} / {total} |" if it else
                   f"| {cfg} | - | {med(cms)} | {med(wms)} | - | {solved} / {total} |")
    return "\n".join(out) + "\n\n" + stamp(meta, "Ablations on the built-in problems")


def smoothing_table(s, meta, problems):
    cfgs = ["default", "no_smoothing", "no_resampling", "raw_corridor"]
    out = ["| problem | " + " | ".join(f"{c}: cold it, self-replay it max, ≤ 3 it" for c in cfgs)
           + " |", "|---|" + "---|" * len(cfgs)]
    for p in problems:
        cells = []
        for cfg in cfgs:
            c, w = s.get((p, cfg, "cold")), s.get((p, cfg, "self_replay"))
            if c is None:
                cells.append("-")
                continue
            cells.append(f"{num(c, 'iter_p50', 0)}, {num(w, 'iter_max', 0)}, {pct(w, 'le3_share')}")
        out.append(f"| {p} | " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n\n" + stamp(meta, "Smoothing ablation")


def replay_table(s, meta, configs):
    scen = sorted({k[0] for k in s})
    out = ["| scenario | warm cycles | it p50 / p90 / max | ≤ 3 it | ms p50 / p99 | prep ms p50 | "
           "ms per it | eval share | cold cycles: it p50, ms p50 |",
           "|---|---|---|---|---|---|---|---|---|"]
    tot, le3 = 0, 0.0
    for sc in scen:
        w, c = s.get((sc, "default", "replay_warm")), s.get((sc, "default", "replay_cold"))
        if w is None:
            continue
        tot += int(w["runs"])
        le3 += float(w["le3_share"] or 0) * int(w["runs"])
        out.append(f"| {sc} | {w['runs']} | {num(w, 'iter_p50', 0)} / {num(w, 'iter_p90', 0)} / "
                   f"{num(w, 'iter_max', 0)} | {pct(w, 'le3_share')} | {num(w, 'ms_p50')} / "
                   f"{num(w, 'ms_p99')} | {num(w, 'prep_ms_p50')} | {num(w, 'ms_per_iter_p50', 3)} "
                   f"| {num(w, 'eval_share')} | {num(c, 'iter_p50', 0)}, {num(c, 'ms_p50')} |")
    out.append(f"\nOver all {tot} warm cycles: {100 * le3 / max(tot, 1):.1f} % in ≤ 3 iterations.\n")
    if len(configs) > 1:
        out.append("| config | " + " | ".join(scen) + " |")
        out.append("|---|" + "---|" * len(scen))
        for cfg in configs:
            cells = []
            for sc in scen:
                w = s.get((sc, cfg, "replay_warm"))
                cells.append(f"{num(w, 'iter_p50', 0)} / {num(w, 'iter_max', 0)}, "
                             f"{pct(w, 'le3_share')}" if w else "-")
            out.append(f"| {cfg} | " + " | ".join(cells) + " |")
        out.append("\n(warm cycles: iterations p50 / max, share in ≤ 3 iterations)\n")
    return "\n".join(out) + "\n" + stamp(meta, "Closed-loop replay")


def fig5_table(s, meta):
    c = s.get(("fig5_obstacle", "default", "cold"))
    a = s.get(("obstacle_accelerate", "default", "cold"))
    return ("| Fig. 5 case | iterations | time ms (cold, p50) | machine, linear solver |\n"
            "|---|---|---|---|\n"
            "| paper | 46 | 89 | Intel i7, MA97 |\n"
            f"| ours, `fig5_obstacle` | {num(c, 'iter_p50', 0)} | {num(c, 'ms_p50')} "
            f"(Ipopt {num(c, 'solve_ms_p50')}, preparation {num(c, 'prep_ms_p50')}) | "
            f"{meta['cpu']}, our LDLᵀ |\n"
            f"| ours, `obstacle_accelerate` (3 -> 8 m/s) | {num(a, 'iter_p50', 0)} | "
            f"{num(a, 'ms_p50')} | same |\n\n" + stamp(meta, "Fig. 5"))


def scenario_stamp(root):
    revs = set()
    runs = os.path.join(root, "runs")
    for d in sorted(os.listdir(runs)):
        try:
            with open(os.path.join(runs, d, "run.json")) as f:
                revs.add(json.load(f).get("git_revision", "?"))
        except (OSError, ValueError):
            pass
    return ", ".join(sorted(revs))


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "results/latest"
    s, meta = load(os.path.join(root, "planner_bench"))
    problems = []
    for (p, _, _) in s:
        if p not in problems:
            problems.append(p)
    configs = []
    for (_, c, _) in s:
        if c not in configs:
            configs.append(c)
    md = ["## Built-in problems\n", builtin_table(s, meta, problems),
          "\n## Fig. 5 against the paper\n", fig5_table(s, meta),
          "\n## Ablations\n", ablation_table(s, meta, problems, [c for c in configs if c != "default"]),
          "\n## Smoothing ablation\n", smoothing_table(s, meta, problems)]
    rep = os.path.join(root, "replay")
    if os.path.exists(os.path.join(rep, "summary.csv")):
        rs, rmeta = load(rep)
        rconfigs = []
        for (_, c, _) in rs:
            if c not in rconfigs:
                rconfigs.append(c)
        md += ["\n## Closed-loop replay\n", replay_table(rs, rmeta, rconfigs)]
    sc = os.path.join(root, "scenarios.md")
    if os.path.exists(sc):
        with open(sc) as f:
            md += ["\n## Scenarios\n", f.read(),
                   f"\n*Scenarios: revision {scenario_stamp(root)}, one run each with recording "
                   f"(plans, corridors, problems.bin). Made by `scripts/bench.sh` (`testbed report`).*\n"]
    with open(os.path.join(root, "tables.md"), "w") as f:
        f.write("\n".join(md))
    print(os.path.join(root, "tables.md"))


if __name__ == "__main__":
    main()
