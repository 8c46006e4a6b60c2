#!/usr/bin/env bash
# Kills a running `mend falsify` with SIGKILL at three random moments and interrupts it once with
# SIGINT (exit 130), resuming it each time, and checks that falsify.jsonl, iterations.jsonl and
# modes.json equal those of an uninterrupted run, byte for byte. The moments are drawn from
# SEED, so that a failure can be replayed.
#
#   falsify_kill_resume_test.sh MEND CONFIG WORKDIR [SEED]
set -euo pipefail

mend=$1 config=$2 work=$3 seed=${4:-5}
flags=(falsify --config "$config" --method ce --budget 60 --ce-samples 20 --seed 2)
rm -rf "$work"
mkdir -p "$work"

echo "uninterrupted run"
start=$(date +%s%N)
"$mend" "${flags[@]}" --jobs 2 --no-pictures --out "$work/whole" > "$work/whole.log" 2>&1 ||
  { cat "$work/whole.log"; echo "FAIL: the uninterrupted run failed"; exit 1; }
whole_ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "  $(wc -l < "$work/whole/falsify.jsonl") trials in $whole_ms ms"

RANDOM=$seed
dir=$work/killed
lines() { if [ -f "$dir/falsify.jsonl" ]; then wc -l < "$dir/falsify.jsonl"; else echo 0; fi; }
partial=0
for kill in 1 2 3 4; do
  args=("${flags[@]}")
  [ -f "$dir/falsify.json" ] && args=(falsify --resume)
  signal=KILL
  [ "$kill" -eq 3 ] && signal=INT
  wait_ms=$(( whole_ms / 8 + RANDOM % (whole_ms / 3) ))
  "$mend" "${args[@]}" --jobs 2 --no-pictures --out "$dir" > "$work/kill$kill.log" 2>&1 &
  pid=$!
  sleep "$(( wait_ms / 1000 )).$(printf '%03d' $(( wait_ms % 1000 )))"
  kill -"$signal" "$pid" 2>/dev/null || true
  code=0
  wait "$pid" 2>/dev/null || code=$?
  echo "  $signal after $wait_ms ms: exit $code, $(lines) trials on disk"
  if [ "$(lines)" -lt 60 ]; then
    partial=$((partial + 1))
    if [ "$signal" = INT ] && [ "$code" -ne 130 ] && [ "$code" -ne 0 ]; then
      cat "$work/kill$kill.log"; echo "FAIL: SIGINT gave exit $code, not 130"; exit 1
    fi
  fi
done
if [ "$partial" -lt 2 ]; then
  echo "FAIL: only $partial of the 4 interruptions landed before the search's end"
  exit 1
fi

echo "final resume"
if [ -f "$dir/falsify.json" ]; then args=(falsify --resume); else args=("${flags[@]}"); fi
"$mend" "${args[@]}" --jobs 2 --no-pictures --out "$dir" > "$work/final.log" 2>&1 ||
  { cat "$work/final.log"; echo "FAIL: the final resume failed"; exit 1; }

status=0
# modes.json names its directory in the replay commands
sed "s|$work/whole|DIR|g" "$work/whole/modes.json" > "$work/whole-modes.json"
sed "s|$dir|DIR|g" "$dir/modes.json" > "$work/killed-modes.json"
grep -q '"replay": "mend falsify --out DIR --replay' "$work/whole-modes.json" ||
  { echo "FAIL: the uninterrupted run found no mode"; exit 1; }
for file in falsify.jsonl iterations.jsonl modes.json; do
  whole=$work/whole/$file killed=$dir/$file
  [ "$file" = modes.json ] && whole=$work/whole-modes.json killed=$work/killed-modes.json
  if cmp -s "$whole" "$killed"; then
    echo "  $file: identical"
  else
    echo "FAIL: $file differs from the uninterrupted run's"
    status=1
  fi
done
exit $status
