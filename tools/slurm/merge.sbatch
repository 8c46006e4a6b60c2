#!/usr/bin/env bash
# tools/slurm/merge.sbatch: join the shards of a mend campaign and write its report.
#
#   MEND=build/tools/mend OUT=runs/std sbatch --dependency=afterok:<array job id> \
#     tools/slurm/merge.sbatch
#
# Runs `mend campaign --merge $OUT/shard-0 $OUT/shard-1 ... --out $OUT/campaign`, which writes
# the results.jsonl and summary.json an unsharded run writes, then `mend report $OUT/campaign`
# ($OUT/campaign/report.html). The merge goes into a directory of its own: mend writes only
# into an empty directory or a campaign's, and $OUT holds the shards and the logs. tools/slurm/submit.sh submits it after tools/slurm/campaign.sbatch.
#
# Settings come from the environment (sbatch hands the caller's environment to the job):
#   MEND    the mend binary (required)
#   OUT     the campaign's output directory, holding shard-0 ... shard-<N-1> (required)
#   SHARDS  N: exactly shard-0 ... shard-<N-1> must be there (default: as many as there are;
#           submit.sh sets it)
# Relative paths start at the directory sbatch was called in (the job's working directory).
#SBATCH --job-name=mend-merge
#SBATCH --output=%x-%j.out
set -euo pipefail

die() { echo "merge.sbatch: error: $*" >&2; exit 2; }
need() { [ -n "${!1:-}" ] || die "$1 is not set (e.g. $2); see the top of tools/slurm/merge.sbatch"; }

need MEND MEND=build/tools/mend
need OUT OUT=runs/std
command -v -- "$MEND" >/dev/null || die "MEND=$MEND is not an executable (working directory $PWD)"
[ -d "$OUT" ] || die "OUT=$OUT: no such directory (working directory $PWD)"

# the shard directories by index, so that shard-10 comes after shard-9
declare -a by_index=()
for dir in "$OUT"/shard-*; do
  [ -d "$dir" ] || continue
  index=${dir##*/shard-}
  [[ $index =~ ^(0|[1-9][0-9]*)$ ]] || die "$dir: not a shard directory (shard-<index>)"
  by_index[index]=$dir
done
[ ${#by_index[@]} -gt 0 ] || die "no shard directories $OUT/shard-*: did the campaign array run?"
count=${SHARDS:-${#by_index[@]}}
[[ $count =~ ^[1-9][0-9]*$ ]] || die "SHARDS=$count is not a positive integer"
for ((i = 0; i < count; i++)); do
  [ -n "${by_index[i]:-}" ] || die "$OUT/shard-$i is missing (expected shard-0 ... shard-$((count - 1)))"
done
[ ${#by_index[@]} = "$count" ] \
  || die "$OUT holds ${#by_index[@]} shard directories, expected $count:" \
         "remove those left from an earlier campaign (shard-$count and up)"
shards=("${by_index[@]}")

echo "merge.sbatch: job ${SLURM_JOB_ID:-?} on $(hostname), $(date -u +%FT%TZ):" \
     "merging ${#shards[@]} shards into $OUT/campaign"
"$MEND" campaign --merge "${shards[@]}" --out "$OUT/campaign"
"$MEND" report "$OUT/campaign"
echo "merge.sbatch: wrote $OUT/campaign/results.jsonl, $OUT/campaign/summary.json and" \
     "$OUT/campaign/report.html"
