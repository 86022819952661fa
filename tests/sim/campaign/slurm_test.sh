#!/usr/bin/env bash
# The campaign on a real Slurm (Debian's slurm-wlm and munge, a single-node cluster started
# here): submitted through scripts/slurm_campaign.sh in 2 shards with --wait, merged by the
# dependent job, and compared with the same campaign run on one machine. The daemons this test
# starts are stopped by their pid files, also when it fails.
set -euo pipefail
testbed=$1 root=$2
campaign=$root/tests/data/campaign/tiny.yaml
work=$(mktemp -d /tmp/slurm_test_XXXXXX)
cleanup() { bash "$root/scripts/slurm_local_cluster.sh" stop "$work/cluster" || true; }
trap cleanup EXIT
eval "$(bash "$root/scripts/slurm_local_cluster.sh" start "$work/cluster")"
TESTBED=$testbed bash "$root/scripts/slurm_campaign.sh" "$campaign" "$work/slurm" --shards 2 \
  --jobs 1 --wait
ls "$work/slurm/shards"
[ "$(ls "$work/slurm/shards" | wc -l)" -eq 2 ] || { echo "expected 2 shard folders"; exit 1; }
"$testbed" campaign "$campaign" --out "$work/local" --jobs 2 > "$work/local.log"
python3 "$root/tests/sim/campaign/compare_campaigns.py" "$work/slurm" "$work/local"
# Submitting again skips every finished run.
TESTBED=$testbed bash "$root/scripts/slurm_campaign.sh" "$campaign" "$work/slurm" --shards 2 --wait
grep -q "0 runs started, 3 already done" "$work/slurm/slurm/shard_1.log"
grep -q "0 runs started, 3 already done" "$work/slurm/slurm/shard_2.log"
rm -rf "$work/slurm" "$work/local"
echo "slurm campaign: PASS"
