#!/usr/bin/env bash
# The test of a behaviour-preserving refactor of the closed loop: runs every shipped scenario
# (scenarios/*.yaml) with --iteration-budget 60 (no wall clock, so runs are deterministic) with a
# baseline testbed and with the new one, and compares what they wrote: trajectory.csv,
# actors.csv, plans.csv, corridors.csv and road.csv byte for byte, cycles.csv without its timing
# columns (solve_ms, corridor_ms), and summary.json without its timings (latency_ms,
# time_split_ms, realtime_factor).
# Usage: scripts/refactor_check.sh BASELINE NEW [OUT] [JOBS]
#   BASELINE  a testbed executable, or the runs/ folder of an earlier check of the same scenarios
#             (OUT/baseline), to reuse its runs
#   NEW       a testbed executable (e.g. build/sim/testbed), or a runs/ folder as for BASELINE
#   OUT       where the runs go (default /tmp/refactor_check); OUT/baseline, OUT/new
#   JOBS      runs at a time (default 2)
# Prints one line per scenario (same / DIFFERS: file) and exits 1 if any differs.
set -euo pipefail
cd "$(dirname "$0")/.."
base="$1"
new="$2"
out="${3:-/tmp/refactor_check}"
jobs="${4:-2}"

run_all() {  # exe dir
  rm -rf "$2"
  mkdir -p "$2"
  ls scenarios/*.yaml | xargs -P "$jobs" -I{} sh -c \
    'n=$(basename {} .yaml); "$0" run {} --out "$1/$n" --iteration-budget 60 > "$1/$n.log" 2>&1 || true' \
    "$1" "$2"
}

# A folder of runs is used as it is; an executable runs every scenario into $out/$2.
runs_of() {
  if [ -d "$1" ]; then
    echo "$1"
  else
    [ -x "$1" ] || { echo "refactor_check: $1: not an executable or folder" >&2; exit 2; }
    run_all "$1" "$out/$2"
    echo "$out/$2"
  fi
}
base_runs=$(runs_of "$base" baseline)
new_runs=$(runs_of "$new" new)

# cycles.csv without solve_ms (5) and corridor_ms (8); summary.json without timings.
strip_cycles() { cut -d, -f1-4,6-7,9- "$1"; }
strip_summary() {
  python3 -c 'import json,sys
s = json.load(open(sys.argv[1]))
for k in ("latency_ms", "time_split_ms", "realtime_factor"): s.pop(k, None)
print(json.dumps(s, sort_keys=True, indent=1))' "$1"
}

status=0
for y in scenarios/*.yaml; do
  n=$(basename "$y" .yaml)
  a="$base_runs/$n"
  b="$new_runs/$n"
  bad=""
  for f in trajectory.csv actors.csv plans.csv corridors.csv road.csv cycles.csv summary.json; do
    if [ ! -f "$a/$f" ] || [ ! -f "$b/$f" ]; then
      [ -f "$a/$f" ] || [ -f "$b/$f" ] && bad="$bad $f(missing)"
      continue
    fi
    case "$f" in
      cycles.csv) cmp -s <(strip_cycles "$a/$f") <(strip_cycles "$b/$f") || bad="$bad $f" ;;
      summary.json) cmp -s <(strip_summary "$a/$f") <(strip_summary "$b/$f") || bad="$bad $f" ;;
      *) cmp -s "$a/$f" "$b/$f" || bad="$bad $f" ;;
    esac
  done
  [ -f "$a/trajectory.csv" ] || bad="$bad (no baseline run)"
  outcome=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["outcome"])' \
    "$b/summary.json" 2>/dev/null || echo "?")
  if [ -z "$bad" ]; then
    echo "same     $n ($outcome, $(($(wc -l < "$b/trajectory.csv") - 1)) trajectory rows)"
  else
    echo "DIFFERS  $n:$bad"
    status=1
  fi
done
echo "revision $(git describe --always --dirty), baseline $base, new $new"
exit $status
