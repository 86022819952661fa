#!/usr/bin/env python3
"""Fuzz test of the testbed's input files (CTest label `fuzz`).

Mutates the shipped scenario files and the problem files in tests/data at random with a fixed
seed (numbers scaled by powers of ten and negated, NaN/inf, keys dropped and duplicated, lists
emptied and truncated, strings and values replaced), runs each mutant (`testbed run` or
`planner_bench --problem`) with a wall-clock limit and a memory limit (RLIMIT_AS, as `ulimit -v`),
and checks for every one:
  - it ends within its limit, never by a signal, with exit code 0, 1 or 2;
  - exit 2 leaves nothing that looks like a finished run: no summary.json (testbed) or
    result.json (planner_bench), unless the summary records the run as outcome `error`
    (an error inside SUMO is reported that way), and stderr says what was wrong;
  - exit 0 or 1 leaves a finished run: summary.json with an outcome other than error, and as many
    cycles.csv rows as the summary's cycles (testbed), or result.json (planner_bench).
Prints a JSON report (counts by exit code, every failure with its mutation and the command to
reproduce it) and exits 1 if any mutant failed.
"""
import argparse
import copy
import json
import os
import random
import resource
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import yaml

STRINGS = ["", "x", "E0", "../", "nan", "1e999", "-1", "ü" * 3, "a" * 5000, "null", "[1, 2"]


def leaves(node, path=()):
    """Every (container, key, path) whose value is a scalar, list or dict."""
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            out.append((node, k, path + (str(k),)))
            out.extend(leaves(v, path + (str(k),)))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out.append((node, i, path + (str(i),)))
            out.extend(leaves(v, path + (str(i),)))
    return out


def mutate_tree(rng, tree):
    """One mutation in place; returns its description (None if nothing fitted)."""
    spots = leaves(tree)
    numbers = [s for s in spots if isinstance(s[0][s[1]], (int, float)) and
               not isinstance(s[0][s[1]], bool)]
    dicts = [s for s in spots if isinstance(s[0][s[1]], dict) and s[0][s[1]]] + [(None, None, ())]
    lists = [s for s in spots if isinstance(s[0][s[1]], list)]
    strings = [s for s in spots if isinstance(s[0][s[1]], str)]
    kind = rng.choice(["scale", "scale", "scale", "negate", "special", "drop", "empty",
                       "truncate", "string", "retype"])
    if kind in ("scale", "negate", "special") and numbers:
        c, k, p = rng.choice(numbers)
        old = c[k]
        if kind == "scale":
            e = rng.choice([-9, -6, -3, -2, -1, 1, 2, 3, 6, 9])
            c[k] = old * 10.0 ** e * rng.choice([1, 1, -1])
        elif kind == "negate":
            c[k] = -old if old != 0 else -1.0
        else:
            c[k] = rng.choice([float("nan"), float("inf"), -float("inf"), 1e308, 0, -0.0])
        return f"{kind} {'.'.join(p)}: {old!r} -> {c[k]!r}"
    if kind == "drop":
        c, k, p = rng.choice(dicts)
        d = tree if c is None else c[k]
        if isinstance(d, dict) and d:
            key = rng.choice(list(d))
            del d[key]
            return f"drop {'.'.join(p + (str(key),))}"
    if kind in ("empty", "truncate") and lists:
        c, k, p = rng.choice(lists)
        old = len(c[k])
        c[k] = [] if kind == "empty" else c[k][: rng.randrange(0, max(1, old))]
        return f"{kind} {'.'.join(p)}: {old} -> {len(c[k])} entries"
    if kind == "string" and strings:
        c, k, p = rng.choice(strings)
        c[k] = rng.choice(STRINGS)
        return f"string {'.'.join(p)} -> {c[k][:20]!r}"
    if spots:
        c, k, p = rng.choice(spots)
        c[k] = rng.choice(["text", [], {}, [1, 2], {"a": 1}, None, True])
        return f"retype {'.'.join(p)} -> {c[k]!r}"
    return None


def duplicate_yaml_key(rng, text):
    """Duplicates one `key: value` line (block style), the same key twice in one mapping."""
    lines = text.splitlines()
    cand = [i for i, l in enumerate(lines) if ":" in l and not l.lstrip().startswith("-")
            and not l.rstrip().endswith(":")]
    if not cand:
        return text, None
    i = rng.choice(cand)
    lines.insert(i + 1, lines[i])
    return "\n".join(lines) + "\n", f"duplicate line {lines[i].strip()[:40]!r}"


def duplicate_json_key(rng, tree):
    """Serializes the tree with one key of one object written twice (the first with 0)."""
    objs = [s[0][s[1]] for s in leaves(tree) if isinstance(s[0][s[1]], dict) and s[0][s[1]]]
    objs.append(tree)
    target = rng.choice(objs)
    key = rng.choice(list(target))

    def dump(o):
        if isinstance(o, dict):
            parts = [json.dumps(k) + ": " + dump(v) for k, v in o.items()]
            if o is target:
                parts.insert(0, json.dumps(key) + ": 0")
            return "{" + ", ".join(parts) + "}"
        if isinstance(o, list):
            return "[" + ", ".join(dump(v) for v in o) + "]"
        return json.dumps(o)

    return dump(tree), f"duplicate key {key!r}"


def scenario_mutant(rng, base):
    tree = copy.deepcopy(base)
    done = []
    for _ in range(rng.choice([1, 1, 2, 3])):
        if rng.random() < 0.12:
            done.append("DUP")
            continue
        m = mutate_tree(rng, tree)
        if m:
            done.append(m)
    text = yaml.safe_dump(tree, default_flow_style=False, sort_keys=False, allow_unicode=True)
    for i, m in enumerate(done):
        if m == "DUP":
            text, d = duplicate_yaml_key(rng, text)
            done[i] = d or "no duplicate"
    return text, done


def problem_mutant(rng, base):
    tree = copy.deepcopy(base)
    done = []
    dup = False
    for _ in range(rng.choice([1, 1, 2, 3])):
        if rng.random() < 0.12:
            dup = True
            continue
        m = mutate_tree(rng, tree)
        if m:
            done.append(m)
    if dup:
        text, d = duplicate_json_key(rng, tree)
        done.append(d)
    else:
        text = json.dumps(tree, allow_nan=True)
    return text, done


def run(cmd, limit_s, vmem_mb, log):
    def limits():
        if vmem_mb > 0:
            b = vmem_mb << 20
            resource.setrlimit(resource.RLIMIT_AS, (b, b))
    t0 = time.monotonic()
    with open(log, "w") as err:
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, preexec_fn=limits)
        try:
            rc = p.wait(timeout=limit_s)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
            rc = "timeout"
    return rc, time.monotonic() - t0


def check_testbed(rc, out, err):
    summary = os.path.join(out, "summary.json")
    if rc == 2:
        if not err.strip():
            return "exit 2 without a message"
        if os.path.exists(summary):
            s = json.load(open(summary))
            if s.get("outcome") != "error" or not s.get("reason"):
                return "exit 2 left summary.json with outcome " + str(s.get("outcome"))
        return None
    if not os.path.exists(summary):
        return f"exit {rc} without summary.json"
    s = json.load(open(summary))
    if s.get("outcome") == "error":
        return f"exit {rc} with outcome error"
    rows = sum(1 for _ in open(os.path.join(out, "cycles.csv"))) - 1
    if rows != s.get("cycles"):
        return f"cycles.csv has {rows} rows, summary says {s.get('cycles')}"
    return None


def check_bench(rc, out, err):
    results = []
    for root, _, files in os.walk(out):
        results += [f for f in files if f == "result.json"]
    if rc == 2:
        if not err.strip():
            return "exit 2 without a message"
        return "exit 2 left result.json" if results else None
    return None if results else f"exit {rc} without result.json"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--testbed", required=True)
    ap.add_argument("--bench", required=True)
    ap.add_argument("--scenarios", required=True)
    ap.add_argument("--problems", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--scenario-mutants", type=int, default=100)
    ap.add_argument("--problem-mutants", type=int, default=60)
    ap.add_argument("--base-duration", type=float, default=5.0,
                    help="shipped scenarios are cut to this duration before mutating [s]")
    ap.add_argument("--limit-s", type=float, default=90.0)
    ap.add_argument("--vmem-mb", type=int, default=2048, help="0: no memory limit")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()

    rng = random.Random(a.seed)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    bases = []
    for f in sorted(os.listdir(a.scenarios)):
        if f.endswith(".yaml"):
            t = yaml.safe_load(open(os.path.join(a.scenarios, f)))
            t["map"] = os.path.abspath(os.path.join(a.scenarios, t["map"]))
            t["duration"] = min(t["duration"], a.base_duration)
            bases.append(t)
    problems = [json.load(open(os.path.join(a.problems, f)))
                for f in sorted(os.listdir(a.problems)) if f.endswith(".json")]

    jobs = []
    for i in range(a.scenario_mutants):
        text, what = scenario_mutant(rng, rng.choice(bases))
        f = os.path.join(a.work, f"s{i:04d}.yaml")
        open(f, "w").write(text)
        out = os.path.join(a.work, f"s{i:04d}_out")
        jobs.append(("testbed", f, what, [a.testbed, "run", f, "--out", out, "--no-plans"], out))
    for i in range(a.problem_mutants):
        text, what = problem_mutant(rng, rng.choice(problems))
        f = os.path.join(a.work, f"p{i:04d}.json")
        open(f, "w").write(text)
        out = os.path.join(a.work, f"p{i:04d}_out")
        jobs.append(("bench", f, what, [a.bench, "--problem", f, "--out", out], out))

    def one(job):
        tool, f, what, cmd, out = job
        log = f + ".log"
        rc, secs = run(cmd, a.limit_s, a.vmem_mb, log)
        err = open(log, errors="replace").read()
        if rc == "timeout":
            problem = f"did not end within {a.limit_s} s"
        elif rc < 0:
            problem = f"ended by signal {-rc}"
        elif rc not in (0, 1, 2):
            problem = f"exit code {rc}"
        else:
            problem = (check_testbed if tool == "testbed" else check_bench)(rc, out, err)
        return {"tool": tool, "file": f, "mutations": what, "exit": rc, "seconds": round(secs, 2),
                "problem": problem, "stderr": err.strip().splitlines()[-1:] if err else [],
                "command": " ".join(cmd)}

    t0 = time.monotonic()
    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        results = list(ex.map(one, jobs))
    failures = [r for r in results if r["problem"]]
    by_exit = {}
    for r in results:
        key = f"{r['tool']} exit {r['exit']}"
        by_exit[key] = by_exit.get(key, 0) + 1
    try:
        rev = subprocess.run(["git", "-C", a.scenarios, "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True).stdout.strip() or "unknown"
    except OSError:
        rev = "unknown"
    report = {"git_revision": rev, "seed": a.seed, "mutants": len(results), "by_exit": dict(sorted(by_exit.items())),
              "failures": failures, "wall_s": round(time.monotonic() - t0, 1),
              "slowest_s": max(r["seconds"] for r in results)}
    json.dump(report, open(os.path.join(a.work, "report.json"), "w"), indent=2)
    print(json.dumps({k: v for k, v in report.items() if k != "failures"}, indent=2))
    for r in failures:
        print(f"FAIL {r['file']}: {r['problem']}\n  mutations: {r['mutations']}\n"
              f"  stderr: {r['stderr']}\n  reproduce: {r['command']}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
