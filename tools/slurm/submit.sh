#!/usr/bin/env bash
# tools/slurm/submit.sh: submit a sharded mend campaign to Slurm: the job array of
# tools/slurm/campaign.sbatch, then tools/slurm/merge.sbatch once every task has succeeded.
#
#   MEND=build/tools/mend CONFIG=bench/campaigns/standard.toml OUT=runs/std \
#     tools/slurm/submit.sh --shards 8 [--cpus-per-task C] [--max-running K] [--wait] \
#     [-- SBATCH_OPTION...]
#
#   --shards N         array tasks, one shard each (or set SHARDS)
#   --cpus-per-task C  CPUs of each shard task, and its default JOBS (default 1)
#   --max-running K    at most K shard tasks at once (--array=0-<N-1>%K)
#   --wait             return when the merge job ends; fail unless it succeeded
#   -- OPTION...       more sbatch options for both jobs (--partition, --account, --time, ...)
# MEND, CONFIG, OUT (required) and TRIALS, SEED, POLICY, JOBS (optional) are read from the
# environment, as campaign.sbatch describes; relative paths start at the current directory.
# Job logs go to $OUT/logs/. A failed shard cancels the merge job instead of leaving it pending.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
script=submit.sh
# shellcheck source=tools/slurm/options.sh
source "$here/options.sh"
wait=()
extra=()

while [ $# -gt 0 ]; do
  case "$1" in
    --wait) wait=(--wait); shift ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) usage; exit 0 ;;
    *)
      array_option "$@" || die "unknown option '$1' (see --help)"
      shift 2 ;;
  esac
done

need MEND MEND=build/tools/mend
need CONFIG CONFIG=bench/campaigns/standard.toml
need OUT OUT=runs/std
check_array_options
command -v -- "$MEND" >/dev/null || die "MEND=$MEND is not an executable"
[ -f "$CONFIG" ] || die "CONFIG=$CONFIG: no such file"
command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm submit host?"

mkdir -p "$OUT/logs"
export SHARDS=$shards

# --parsable prints "jobid" or "jobid;cluster"
array_id=$(sbatch --parsable --export=ALL --array="$array" --cpus-per-task="$cpus" \
             --output="$OUT/logs/campaign-%A_%a.out" "${extra[@]}" "$here/campaign.sbatch") \
  || die "submitting the campaign array failed (see sbatch's message above)"
array_id=${array_id%%;*}
echo "submit.sh: campaign array job $array_id ($shards tasks), logs $OUT/logs/campaign-${array_id}_*.out"

merge_args=(--parsable --export=ALL --dependency="afterok:$array_id" --kill-on-invalid-dep=yes
            --output="$OUT/logs/merge-%j.out" "${extra[@]}")
if [ ${#wait[@]} -eq 0 ]; then
  merge_id=$(sbatch "${merge_args[@]}" "$here/merge.sbatch") || {
    scancel "$array_id" || true
    die "submitting the merge job failed (see above); cancelled array job $array_id"
  }
  merge_id=${merge_id%%;*}
  echo "submit.sh: merge job ${merge_id} after it, log $OUT/logs/merge-${merge_id}.out"
  exit 0
fi

# with --wait, sbatch prints the job id at once and returns when the job ends
shopt -s lastpipe
merge_id=
set +e
sbatch "${merge_args[@]}" --wait "$here/merge.sbatch" | while IFS= read -r line; do
  merge_id=${line%%;*}
  echo "submit.sh: merge job $merge_id after it, waiting; log $OUT/logs/merge-$merge_id.out"
done
rc=${PIPESTATUS[0]}
set -e
if [ -z "$merge_id" ]; then
  scancel "$array_id" || true
  die "submitting the merge job failed (see above); cancelled array job $array_id"
fi
# sbatch --wait returns 0 for a job cancelled before it started (a failed shard does that)
state=$(scontrol show job -o "$merge_id" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2) || true
[ -n "$state" ] || state=$(sacct -n -X -P -j "$merge_id" -o State 2>/dev/null | head -n 1) || true
if [ "$rc" -ne 0 ] || { [ -n "$state" ] && [ "$state" != COMPLETED ]; }; then
  echo "submit.sh: error: merge job $merge_id did not succeed (state ${state:-unknown}, exit" \
       "status $rc); a failed shard cancels it: see $OUT/logs/" >&2
  exit 1
fi
echo "submit.sh: done: $OUT/campaign/results.jsonl, $OUT/campaign/summary.json," \
     "$OUT/campaign/report.html"
