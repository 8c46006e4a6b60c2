#!/usr/bin/env bash
# The same seed and config give the same bytes whatever --jobs is: a discovery (with
# the chain and its follow-up, --policy mend) and a
# campaign, each with --jobs 1, 2 and 8 (8 workers: four per core on a 2-core machine),
# compared byte for byte: discovery.json and the snapshots; results.jsonl and summary.json. The
# start-up lines must name the worker count asked for.
#
#   jobs_determinism_test.sh MEND CONFIG WORKDIR [DISCOVERY_TRIALS] [CAMPAIGN_TRIALS]
set -euo pipefail

mend=$1 config=$2 work=$3 discovery_trials=${4:-20} campaign_trials=${5:-6}
rm -rf "$work"
mkdir -p "$work"
status=0
# stand for a 16-thread machine, so that --jobs 8 runs 8 workers here (the cap is twice the
# hardware threads)
export MEND_HARDWARE_THREADS=16

same() {  # same FILE DIR_A DIR_B
  if cmp -s "$2/$1" "$3/$1"; then
    echo "  $1: identical"
  else
    echo "FAIL: $1 of $(basename "$2") and $(basename "$3") differ"
    diff <(tr ',' '\n' < "$2/$1") <(tr ',' '\n' < "$3/$1") | head -20 || true
    status=1
  fi
}

for jobs in 1 2 8; do
  echo "discover --jobs $jobs"
  "$mend" discover --action move-hand-to-grasp --trials "$discovery_trials" --seed 3 --policy mend \
    --jobs "$jobs" --out "$work/discover-$jobs" > "$work/discover-$jobs.log" 2>&1 ||
    { cat "$work/discover-$jobs.log"; echo "FAIL: discover --jobs $jobs"; exit 1; }
  echo "campaign --jobs $jobs"
  "$mend" campaign --config "$config" --trials "$campaign_trials" --jobs "$jobs" \
    --out "$work/campaign-$jobs" > "$work/campaign-$jobs.log" 2>&1 ||
    { cat "$work/campaign-$jobs.log"; echo "FAIL: campaign --jobs $jobs"; exit 1; }
done
for jobs in 1 2 8; do
  grep -q ", $jobs worker thread(s)" "$work/discover-$jobs.log" ||
    { echo "FAIL: discover --jobs $jobs did not run $jobs workers"; status=1; }
  grep -q ", $jobs worker thread(s)" "$work/campaign-$jobs.log" ||
    { echo "FAIL: campaign --jobs $jobs did not run $jobs workers"; status=1; }
done
for jobs in 2 8; do
  echo "--jobs 1 against --jobs $jobs"
  same discovery.json "$work/discover-1" "$work/discover-$jobs"
  for png in $(cd "$work/discover-1" && find snapshots -name '*.png' 2>/dev/null | sort); do
    same "$png" "$work/discover-1" "$work/discover-$jobs"
  done
  same results.jsonl "$work/campaign-1" "$work/campaign-$jobs"
  same summary.json "$work/campaign-1" "$work/campaign-$jobs"
  for png in $(cd "$work/campaign-1" && find snapshots -name '*.png' | sort); do
    same "$png" "$work/campaign-1" "$work/campaign-$jobs"
  done
done
[ $status = 0 ] && echo "PASS"
exit $status
