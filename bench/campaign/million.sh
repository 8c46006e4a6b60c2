#!/usr/bin/env bash
# bench/campaign/million.sh: `mend campaign --merge` and `mend report` on a campaign of a
# million trials (issue 19). Generates N trials under every policy of smoke.toml as S shard
# directories (bench_campaign_generate: records shaped like real ones, no physics), merges
# them, writes the report, and prints the peak RSS and wall time of each step
# (/usr/bin/time -v). If the merge fails, the merged directory is generated instead
# (--shards 0) and summarised by the finish step alone (--finish), so that the report can
# still be measured, and the script exits 1 at the end.
#   bench/campaign/million.sh [--trials N] [--shards S] [--dir DIR] [--mend MEND]
#                             [--generate GENERATOR]
# Defaults: N 1000000, S 100, DIR /tmp/mend-million (emptied first; it must lie outside the
# repository: 10^6 trials of 6 policies take about 9.5 GB twice), build/tools/mend and
# build/bench/campaign/bench_campaign_generate.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
trials=1000000 shards=100 dir=/tmp/mend-million
mend=$root/build/tools/mend generate=$root/build/bench/campaign/bench_campaign_generate
while (($#)); do
  case $1 in
    --trials) trials=$2 ;;
    --shards) shards=$2 ;;
    --dir) dir=$2 ;;
    --mend) mend=$2 ;;
    --generate) generate=$2 ;;
    *) echo "usage: $0 [--trials N] [--shards S] [--dir DIR] [--mend MEND] [--generate GEN]" >&2
       exit 2 ;;
  esac
  shift 2
done
[[ -x /usr/bin/time ]] || {
  echo "$0: /usr/bin/time is missing (the Debian package time; tools/setup.sh installs it)" >&2
  exit 2
}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
if [[ $dir/ == "$root"/* ]]; then
  echo "$0: $dir is inside the repository; name a directory outside it" >&2
  exit 2
fi
rm -rf "${dir:?}"/shards "$dir"/merged "$dir"/*.time "$dir"/*.log

# measure NAME COMMAND...: runs COMMAND under /usr/bin/time -v and prints its table row
measure() {
  local name=$1 rc=0
  shift
  /usr/bin/time -v -o "$dir/$name.time" "$@" >"$dir/$name.log" 2>&1 || rc=$?
  local rss wall
  rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$dir/$name.time")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$dir/$name.time")
  printf '%-16s %6s %14s kB %12s\n' "$name" "$rc" "$rss" "$wall"
  return "$rc"
}

echo "$trials trials, $shards shards, in $dir"
printf '%-16s %6s %17s %12s\n' step exit "peak RSS" wall
measure generate "$generate" --out "$dir/shards" --trials "$trials" --shards "$shards"
records=$(cat "$dir"/shards/shard-*/results.jsonl | wc -l)
merged=0
measure merge "$mend" campaign --merge "$dir"/shards/shard-* --out "$dir/merged" --no-pictures ||
  merged=$?
if ((merged != 0)); then
  echo "the merge failed (the last lines of $dir/merge.log below); generating the merged directory"
  tail -n 3 "$dir/merge.log"
  rm -rf "$dir/merged"
  measure generate-merged "$generate" --out "$dir/merged" --trials "$trials" --shards 0
  measure finish "$generate" --finish "$dir/merged"
fi
measure report "$mend" report "$dir/merged"
echo "results.jsonl: $records records, $(du -h "$dir/merged/results.jsonl" | cut -f1)"
grep -q "^  \"records\": $records,\$" "$dir/merged/summary.json" || {
  echo "$dir/merged/summary.json does not count $records records" >&2
  exit 1
}
[[ -s $dir/merged/report.html ]] || { echo "no $dir/merged/report.html" >&2; exit 1; }
exit $((merged != 0))
