#!/usr/bin/env bash
# tools/slurm/falsify.sh: a mend falsify search whose iterations run as Slurm job arrays.
#
#   MEND=build/tools/mend OUT=runs/f tools/slurm/falsify.sh --shards 8 [--cpus-per-task C] \
#     [--max-running K] [--sbatch OPTION]... -- --config bench/campaigns/standard.toml \
#     --method ce --budget 600 --seed 1
#
#   --shards N         array tasks per iteration, one shard each (or set SHARDS)
#   --cpus-per-task C  CPUs of each shard task, and its --jobs (default 1)
#   --max-running K    at most K shard tasks at once (--array=0-<N-1>%K)
#   --sbatch OPTION    one more sbatch option for the arrays (--partition=..., --time=...);
#                      repeat it for more
#   -- OPTION...       the search's options (mend falsify --help), for a new search; when OUT
#                      already holds one (falsify.json), it is continued with its own settings
#                      (--resume), keeping of these only --no-pictures and --compare
# The loop: the coordinator (`mend falsify ... --out OUT --shards N`, run here) joins what the
# shards of an iteration wrote and stops (exit 75) at the next iteration; that iteration's array
# runs (sbatch --wait, tools/slurm/falsify-shard.sbatch); again, until the coordinator exits 0
# after writing modes.json and report.html (their pictures and --compare's replays run here,
# on --jobs JOBS threads, default all). The files are those of an unsharded search, byte for
# byte. Killed, run it again: every step resumes. Array logs go to OUT/logs/.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
script=falsify.sh
# shellcheck source=tools/slurm/options.sh
source "$here/options.sh"
sbatch_options=()
search=()

while [ $# -gt 0 ]; do
  case "$1" in
    --sbatch) [ $# -ge 2 ] || die "--sbatch needs an option"; sbatch_options+=("$2"); shift 2 ;;
    --) shift; search=("$@"); break ;;
    -h|--help) usage; exit 0 ;;
    *)
      array_option "$@" || die "unknown option '$1' (see --help; the search's options go after --)"
      shift 2 ;;
  esac
done

need MEND MEND=build/tools/mend
need OUT OUT=runs/f
check_array_options
[ -z "${JOBS:-}" ] || is_count "$JOBS" || die "JOBS=$JOBS is not a positive integer"
command -v -- "$MEND" >/dev/null || die "MEND=$MEND is not an executable"
command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm submit host?"
export MEND OUT

# what a resumed coordinator keeps of the search's options: those of the end, not of the trials
ending=()
for ((i = 0; i < ${#search[@]}; i++)); do
  case "${search[i]}" in
    --no-pictures|--compare=*) ending+=("${search[i]}") ;;
    --compare) ending+=("${search[i]}" "${search[i + 1]:-}"); i=$((i + 1)) ;;
  esac
done

last=
while :; do
  if [ -f "$OUT/falsify.json" ]; then args=(--resume "${ending[@]}"); else args=("${search[@]}"); fi
  set +e
  said=$("$MEND" falsify "${args[@]}" --out "$OUT" --shards "$shards" ${JOBS:+--jobs "$JOBS"})
  rc=$?
  set -e
  printf '%s\n' "$said"
  [ "$rc" = 0 ] && break
  [ "$rc" = 75 ] || die "the coordinator (mend falsify --shards $shards) exited $rc"
  iteration=$(printf '%s\n' "$said" | sed -n 's/^waiting: iteration \([0-9]*\) .*/\1/p')
  [ -n "$iteration" ] || die "the coordinator exited 75 without naming the iteration it waits for"
  [ "$iteration" != "$last" ] \
    || die "iteration $iteration still lacks shards after its array ran: see $OUT/logs/"
  last=$iteration
  mkdir -p "$OUT/logs"
  echo "falsify.sh: iteration $iteration: a job array of $shards tasks, waiting;" \
       "logs $OUT/logs/falsify-$iteration-*.out"
  JOBS=$cpus sbatch --parsable --wait --export=ALL --array="$array" --cpus-per-task="$cpus" \
    --output="$OUT/logs/falsify-$iteration-%A_%a.out" "${sbatch_options[@]}" \
    "$here/falsify-shard.sbatch" >/dev/null \
    || die "the array of iteration $iteration did not succeed (see $OUT/logs/falsify-$iteration-*.out)"
done
echo "falsify.sh: done: $OUT/falsify.jsonl, $OUT/modes.json, $OUT/report.html"
