#!/usr/bin/env python3
"""Splits the time of Planner::plan into the parts of a warm cycle from call-graph perf samples:
reads `perf script -F ip,sym` (stdin: one sample per blank-line separated block, leaf frame
first) and assigns each sample under Planner::plan to the first part in PARTS that one of its
frames matches (so that, e.g., our callbacks called by Ipopt's gradient-based scaling count as
scaling, not as callbacks). Prints a Markdown table: each part's share of plan() and, given the
cycle's time in ms (argument 1), its ms per cycle (share x that time). Argument 2 (optional) is
a label for the heading. Used by scripts/profile_warm_overhead.sh."""
import re
import sys

# (part, regex on a frame's symbol); first match over the parts wins, in this order.
PARTS = [
    ("Ipopt: gradient-based scaling (its evaluations of f', J at the start included)",
     r"StandardScalingBase::DetermineScaling"),
    ("our callbacks: projections (Evaluation::update)", r"planner::Evaluation::update"),
    ("our callbacks: values and derivatives",
     r"planner::IpoptAdapter::(eval_|intermediate_callback|evaluate_start_derivatives)"),
    ("our LDL^T (analysis, factorization, solves)", r"Ma27TSolverInterface|planner::SparseLdl"),
    ("Ipopt: vector spaces, NLP structure, bounds", r"Ipopt::IpoptData::InitializeDataStructures"),
    ("Ipopt: option reading (OptionsList, RegisteredOptions)",
     r"Ipopt::OptionsList::|Ipopt::RegisteredOptions::"),
    ("Ipopt: initialization of its strategy objects (other)",
     r"Ipopt::IpoptAlgorithm::InitializeImpl|Ipopt::AlgorithmStrategyObject::Initialize"),
    ("Ipopt: starting point (push into bounds, multipliers)",
     r"Ipopt::IpoptAlgorithm::InitializeIterates"),
    ("Ipopt: iterations, own code (convergence checks, KKT products, line search, vectors)",
     r"Ipopt::IpoptAlgorithm::Optimize"),
    ("Ipopt: around the algorithm (statistics, finalize_solution)",
     r"Ipopt::IpoptApplication::(call_optimize|ReOptimize|Optimize)"),
    ("new Ipopt application (first solve only)", r"planner::SolverSession::make_app"),
    ("solve: ours around Ipopt (start options, adapter)", r"planner::SolverSession::solve"),
    ("corridor preparation (smoothing, resampling, trees)", r"planner::CorridorCache::prepare"),
    ("problem set-up and pre-check", r"planner::set_up_problem|planner::check_corridor_width"
     r"|planner::\(anonymous namespace\)::precheck|planner::standing_at_travel_limit"),
    ("guess, warm start, multiplier shift",
     r"planner::initial_guess|planner::SolverSession::(bind|shift_duals)|planner::shift_multipliers"),
    ("result extraction", r"planner::interpret_result|planner::\(anonymous namespace\)::record_solve"),
    ("plan(): rest (validation, record of the corridor)", r"planner::Planner::plan"),
]
COMPILED = [(name, re.compile(rx)) for name, rx in PARTS]
PLAN = re.compile(r"planner::Planner::plan\b")


def samples(stream):
    frames = []
    for line in stream:
        line = line.strip()
        if not line:
            if frames:
                yield frames
            frames = []
            continue
        parts = line.split(None, 1)
        frames.append(parts[1] if len(parts) > 1 else parts[0])
    if frames:
        yield frames


def main():
    cycle_ms = float(sys.argv[1]) if len(sys.argv) > 1 else float("nan")
    label = sys.argv[2] if len(sys.argv) > 2 else ""
    counts = {name: 0 for name, _ in PARTS}
    total = in_plan = 0
    for frames in samples(sys.stdin):
        total += 1
        if not any(PLAN.search(f) for f in frames):
            continue
        in_plan += 1
        for name, rx in COMPILED:
            if any(rx.search(f) for f in frames):
                counts[name] += 1
                break
    if in_plan == 0:
        sys.exit("no samples under planner::Planner::plan")
    print(f"{label}: {in_plan} of {total} samples under Planner::plan; "
          f"cycle {cycle_ms:.3f} ms")
    print()
    print("| part | share of plan() | ms per cycle |")
    print("|---|---|---|")
    for name, _ in PARTS:
        share = counts[name] / in_plan
        print(f"| {name} | {100 * share:.1f} % | {share * cycle_ms:.3f} |")


if __name__ == "__main__":
    main()
