#!/usr/bin/env bash
# Runs every shipped scenario (scenarios/*.yaml, not known_failures/) as campaigns run it, with
# --iteration-budget 60 and without plans, two at a time, and writes the README's scenario table
# (scripts/scenario_table.py) to results/scenarios_<time>/scenarios.md, stamped with the revision.
# Exit code 1 if any scenario ended with another outcome than it expects.
# Usage: scripts/scenario_table.sh [JOBS]   (needs build/sim/testbed: scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${1:-2}"
out="results/scenarios_$(date -u +%Y%m%d_%H%M%S)"
mkdir -p "$out/runs"
git describe --always --dirty > "$out/revision"
ls scenarios/*.yaml | xargs -P "$jobs" -I{} sh -c \
  'n=$(basename {} .yaml); ./build/sim/testbed run {} --out "$0/runs/$n" --iteration-budget 60 --no-plans > "$0/runs/$n.log" 2>&1 || true' "$out"
python3 scripts/scenario_table.py "$out"
