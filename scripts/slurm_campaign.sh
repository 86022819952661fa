#!/usr/bin/env bash
# Runs a campaign on a Slurm cluster: one job array (one shard per array task, each running
# its share of the runs, several at a time) and a merge job that depends on it.
#   bash scripts/slurm_campaign.sh FILE OUT --shards N [--jobs J] [--wait] [sbatch options...]
# Prints the job ids. With --wait it returns when the merge job has finished, with its exit
# code. Shard k writes OUT/shards/k/; the merge writes OUT/ (runs.csv, summary.json, report.html).
# A shard that failed or was preempted is redone by running the same command again: finished
# runs are skipped. OUT must be on a file system that every node sees, and the testbed must be
# built there too (TESTBED overrides the executable, default build/sim/testbed).
set -euo pipefail
usage() { echo "usage: $0 CAMPAIGN.yaml OUT --shards N [--jobs J] [--wait] [sbatch options]" >&2; exit 2; }
[ $# -ge 2 ] || usage
file=$(realpath "$1") || usage
out=$2
shift 2
shards="" jobs=1 wait=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards=${2:?}; shift 2 ;;
    --jobs) jobs=${2:?}; shift 2 ;;
    --wait) wait=1; shift ;;
    *) extra+=("$1"); shift ;;
  esac
done
[[ "$shards" =~ ^[0-9]+$ ]] && [ "$shards" -ge 1 ] && [ "$shards" -le 1000 ] ||
  { echo "error: --shards: expected 1..1000 (Slurm's default MaxArraySize is 1001), got '$shards'" >&2; exit 2; }
[[ "$jobs" =~ ^[0-9]+$ ]] && [ "$jobs" -ge 1 ] || { echo "error: --jobs: expected a count, got '$jobs'" >&2; exit 2; }
[ -f "$file" ] || { echo "error: $file: no such campaign file" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
testbed=$(realpath "${TESTBED:-$root/build/sim/testbed}")
[ -x "$testbed" ] || { echo "error: $testbed: not built (bash scripts/build.sh)" >&2; exit 2; }
# Bad campaign files are refused here, before anything is queued.
"$testbed" campaign "$file" --out /dev/null --check-only >/dev/null || exit 2
mkdir -p "$out/shards" "$out/slurm"
out=$(cd "$out" && pwd)

array=$(sbatch --parsable --job-name=campaign --array="1-$shards" --cpus-per-task="$jobs" \
  --output="$out/slurm/shard_%a.log" "${extra[@]}" \
  --wrap="\"$testbed\" campaign \"$file\" --out \"$out/shards/\$SLURM_ARRAY_TASK_ID\" --shard \$SLURM_ARRAY_TASK_ID/$shards --jobs $jobs")
array=${array%%;*}
echo "shards: job array $array ($shards tasks)"
merge_cmd="\"$testbed\" merge \"$out\"/shards/* --out \"$out\""
if [ -n "$wait" ]; then
  echo "merge: waiting for it (after the array)"
  set +e
  sbatch --wait --job-name=campaign-merge --dependency="afterany:$array" \
    --output="$out/slurm/merge.log" "${extra[@]}" --wrap="$merge_cmd" 
  rc=$?
  set -e
  echo "merge finished with exit code $rc (log: $out/slurm/merge.log)"
  exit $rc
fi
merge=$(sbatch --parsable --job-name=campaign-merge --dependency="afterany:$array" \
  --output="$out/slurm/merge.log" "${extra[@]}" --wrap="$merge_cmd")
echo "merge: job ${merge%%;*} (after $array); report: $out/report.html"
