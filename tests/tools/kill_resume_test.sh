#!/usr/bin/env bash
# Kills a running campaign with SIGKILL at five random moments, resuming it each time, and checks
# that the final results.jsonl and summary.json equal those of an uninterrupted run, byte for
# byte. The moments are drawn from SEED, so that a failure can be replayed. The external policy
# py-retry (a Python process per worker) is among the policies: a kill leaves it reading EOF.
#
#   kill_resume_test.sh MEND CONFIG WORKDIR [SEED]
set -euo pipefail

mend=$1 config=$2 work=$3 seed=${4:-12}
flags=(campaign --config "$config" --trials 10 --policy none,fra,mend,py-retry --jobs 2 --no-pictures)
rm -rf "$work"
mkdir -p "$work"

echo "uninterrupted run"
"$mend" "${flags[@]}" --out "$work/whole" > "$work/whole.log" 2>&1 ||
  { cat "$work/whole.log"; echo "FAIL: the uninterrupted run failed"; exit 1; }
records=$(wc -l < "$work/whole/results.jsonl")
echo "  $records records"

# five kills at random moments: kill k waits until the records on disk reach a random target
# (rising from kill to kill, always short of the end), then a random 0-150 ms more, so that
# a kill can land between records or in the middle of one; at least three must land before
# the campaign's end
RANDOM=$seed
dir=$work/killed
partial=0
lines() { if [ -f "$dir/results.jsonl" ]; then wc -l < "$dir/results.jsonl"; else echo 0; fi; }
for kill in 1 2 3 4 5; do
  resume=()
  [ -f "$dir/config.toml" ] && resume=(--resume)
  low=$(( (kill - 1) * (records - 2) / 5 + 1 ))
  target=$(( low + RANDOM % ((records - 2) / 5) ))
  extra_ms=$(( RANDOM % 151 ))
  "$mend" "${flags[@]}" "${resume[@]}" --out "$dir" > "$work/kill$kill.log" 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null && [ "$(lines)" -lt "$target" ]; do sleep 0.01; done
  sleep "0.$(printf '%03d' "$extra_ms")"
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  done_now=$(lines)
  echo "  kill $kill at $target records + $extra_ms ms${resume:+ (resumed)}: $done_now of" \
    "$records records on disk"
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
