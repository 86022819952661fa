#!/usr/bin/env bash
# The quadrature order's integration error: for N = 1..10 Gauss-Legendre nodes per step, the
# largest position error over an 8 s horizon of hard control sequences at the planner's default
# limits, against RK4 at 1000 substeps per step (the test
# StepModel.DefaultQuadratureOrderIsTheSmallestWithinAMillimetre, which also checks that the
# default order is the smallest under 1 mm). Prints a Markdown table stamped with the revision.
# Usage: scripts/quadrature_error.sh (after building planner_tests)
set -euo pipefail
cd "$(dirname "$0")/.."
rev=$(git describe --always --dirty)
csv=$(./build/tests/planner_tests --gtest_filter='StepModel.DefaultQuadratureOrderIsTheSmallestWithinAMillimetre' |
  sed -n '/^quadrature_order,horizon_error_m$/,/^\[/p' | grep -E '^[0-9]+,')
echo "| nodes per step | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | 9 | 10 |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
echo "| position error over 8 s [m] | $(echo "$csv" | cut -d, -f2 | paste -sd'|' | sed 's/|/ | /g') |"
echo
echo "*Quadrature error: revision $rev, made by \`scripts/quadrature_error.sh\`.*"
