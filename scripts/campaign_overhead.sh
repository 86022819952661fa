#!/usr/bin/env bash
# Measures the campaign driver's own overhead on a campaign of 1000 short runs
# (tests/data/campaign/overhead.yaml) and prints it as a Markdown line stamped with the revision:
#   overhead = 1 - (sum of the run processes' lifetimes) / (jobs x the driver's wall time)
# i.e. everything the driver adds around the runs: spawning, waiting for a free slot, bookkeeping,
# writing records, aggregation and the reports. Also the share of one run's lifetime that is the
# process start-up (a testbed process that loads, parses and exits: `testbed run --help`).
#   bash scripts/campaign_overhead.sh [--jobs N] [--campaign FILE]   (TESTBED: the executable)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=2 campaign=tests/data/campaign/overhead.yaml
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --campaign) campaign=$2; shift 2 ;;
    *) echo "usage: $0 [--jobs N] [--campaign FILE]" >&2; exit 2 ;;
  esac
done
testbed=${TESTBED:-./build/sim/testbed}
out=$(mktemp -d /tmp/campaign_overhead_XXXXXX)
trap 'rm -rf "$out"' EXIT
"$testbed" campaign "$campaign" --out "$out/c" --jobs "$jobs" > "$out/log" || [ $? -le 1 ]
start=$(python3 - "$testbed" <<'PY'
import subprocess, sys, time
t = []
for _ in range(20):
    t0 = time.perf_counter()
    subprocess.run([sys.argv[1], "run", "--help"], stdout=subprocess.DEVNULL)
    t.append(time.perf_counter() - t0)
t.sort()
print(t[len(t) // 2])
PY
)
python3 - "$out/c" "$jobs" "$start" <<'PY'
import json, sys
d, jobs, start = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
drv = json.load(open(f"{d}/driver.json"))
s = json.load(open(f"{d}/summary.json"))
rev = ",".join(s["git_revisions"])  # the executable's revision, as its runs recorded it
runs = drv["finished"]
wall = drv["wall_s"] + drv["aggregate_s"]
over = 1 - drv["run_process_s"] / (jobs * wall)
per_run = drv["run_process_s"] / max(runs, 1)
print(f"| {rev} | {runs} | {jobs} | {wall:.1f} | {drv['run_process_s']:.1f} | "
      f"{per_run * 1000:.0f} | {100 * over:.2f} % | {drv['aggregate_s']:.2f} | "
      f"{1000 * start:.0f} ({100 * start / per_run:.0f} % of a run) |")
PY
