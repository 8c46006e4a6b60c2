#!/usr/bin/env bash
# Kills a running campaign with SIGKILL at five random moments, resuming it each time, and checks
# that the final results.jsonl and summary.json equal those of an uninterrupted run, byte for
# byte (issue 12). The moments are drawn from SEED (printed), so a failure can be replayed.
#
#   kill_resume_test.sh MEND CONFIG WORKDIR [SEED]
set -euo pipefail

mend=$1 config=$2 work=$3 seed=${4:-12}
flags=(campaign --config "$config" --trials 10 --policy none,fra,mend --jobs 2 --no-pictures)
rm -rf "$work"
mkdir -p "$work"

echo "uninterrupted run"
start=$(date +%s%N)
"$mend" "${flags[@]}" --out "$work/whole" > "$work/whole.log" 2>&1 ||
  { cat "$work/whole.log"; echo "FAIL: the uninterrupted run failed"; exit 1; }
whole_ms=$(( ($(date +%s%N) - start) / 1000000 ))
records=$(wc -l < "$work/whole/results.jsonl")
echo "  $records records in $whole_ms ms"

# five kills, each after a random share (5-50%) of the uninterrupted run's wall time (a resumed
# run has less left to do); at least three must land before the campaign's end
RANDOM=$seed
dir=$work/killed
partial=0
for kill in 1 2 3 4 5; do
  resume=()
  [ -f "$dir/config.toml" ] && resume=(--resume)
  delay_ms=$(( whole_ms * (5 + RANDOM % 46) / 100 ))
  "$mend" "${flags[@]}" "${resume[@]}" --out "$dir" > "$work/kill$kill.log" 2>&1 &
  pid=$!
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  done_now=0
  [ -f "$dir/results.jsonl" ] && done_now=$(wc -l < "$dir/results.jsonl")
  echo "  kill $kill after $delay_ms ms${resume:+ (resumed)}: $done_now of $records records on disk"
  [ "$done_now" -lt "$records" ] && partial=$((partial + 1))
done
if [ "$partial" -lt 3 ]; then
  echo "FAIL: only $partial of the 5 kills landed before the campaign's end"
  exit 1
fi

echo "final resume"
resume=()
[ -f "$dir/config.toml" ] && resume=(--resume)
"$mend" "${flags[@]}" "${resume[@]}" --out "$dir" > "$work/final.log" 2>&1 ||
  { cat "$work/final.log"; echo "FAIL: the final resume failed"; exit 1; }

status=0
for file in results.jsonl summary.json; do
  if cmp -s "$work/whole/$file" "$dir/$file"; then
    echo "  $file: identical"
  else
    echo "FAIL: $file differs from the uninterrupted run's"
    diff <(tr ',' '\n' < "$work/whole/$file") <(tr ',' '\n' < "$dir/$file") | head -20 || true
    status=1
  fi
done
[ $status = 0 ] && echo "PASS"
exit $status
