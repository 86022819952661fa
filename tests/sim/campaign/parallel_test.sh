#!/usr/bin/env bash
# The campaign through GNU parallel (the README's other way across machines: here one machine,
# --sshlogin adds hosts): 3 shards run by parallel, merged, compared with a single run.
set -euo pipefail
testbed=$1 root=$2
campaign=$root/tests/data/campaign/tiny.yaml
work=$(mktemp -d /tmp/parallel_test_XXXXXX)
trap 'rm -rf "$work"' EXIT
parallel --will-cite --jobs 2 "$testbed" campaign "$campaign" --out "$work/shard_{}" --shard {}/3 \
  ">" "$work/logs_{}.txt" ::: 1 2 3
"$testbed" merge "$work"/shard_* --out "$work/merged" > "$work/merge.log"
"$testbed" campaign "$campaign" --out "$work/local" --jobs 2 > "$work/local.log"
python3 "$root/tests/sim/campaign/compare_campaigns.py" "$work/merged" "$work/local"
echo "parallel campaign: PASS"
