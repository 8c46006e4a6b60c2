#!/usr/bin/env bash
# `mend falsify` with its iterations sharded (--shards N, --shard I/N: what tools/slurm/falsify.sh
# runs as job arrays), by hand: for ce and for ams, the coordinator and three shard tasks per
# iteration, run out of order, with --jobs 1, 2 and 8, one task twice, until the coordinator exits
# 0; falsify.jsonl, iterations.jsonl and modes.json must equal an unsharded run's, byte for byte.
# Then the refusals: a shard file edited by hand (FILE:LINE), a search option with --shard, a shard
# out of range, --shard with --shards; a shard task interrupted (SIGINT) writes no file; and an
# unsharded --resume runs the iterations itself and removes the files tasks left.
#
#   falsify_shard_test.sh MEND CONFIG WORKDIR
set -euo pipefail

mend=$1 config=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

# expect_exit CODE LOG COMMAND...: run COMMAND (stdout and stderr into LOG), require exit CODE
expect_exit() {
  local want=$1 log=$2 code=0
  shift 2
  "$@" > "$log" 2>&1 || code=$?
  [ "$code" = "$want" ] || { cat "$log"; fail "exit $code, not $want: $*"; }
}

# same_files A B: falsify.jsonl, iterations.jsonl and modes.json (its directory names replaced)
same_files() {
  local file
  for file in falsify.jsonl iterations.jsonl; do
    cmp -s "$1/$file" "$2/$file" || fail "$file of $2 differs from $1's"
  done
  cmp -s <(sed "s|$1|DIR|g" "$1/modes.json") <(sed "s|$2|DIR|g" "$2/modes.json") ||
    fail "modes.json of $2 differs from $1's"
  grep -q '"replay": "mend falsify --out DIR --replay' <(sed "s|$1|DIR|g" "$1/modes.json") ||
    fail "$1 found no mode"
  echo "  falsify.jsonl, iterations.jsonl, modes.json: identical"
}

# sharded NAME FLAGS...: the search of FLAGS in WORK/NAME, 3 shards per iteration
sharded() {
  local dir=$work/$1 rounds=0 code
  shift
  expect_exit 75 "$dir.coordinator.log" "$mend" falsify "$@" --shards 3 --out "$dir"
  while :; do
    rounds=$((rounds + 1))
    [ "$rounds" -le 100 ] || fail "the coordinator still waits after 100 iterations"
    expect_exit 0 "$dir.task.log" "$mend" falsify --out "$dir" --shard 2/3 --jobs 8
    expect_exit 0 "$dir.task.log" "$mend" falsify --out "$dir" --shard 0/3 --jobs 1
    expect_exit 0 "$dir.task.log" "$mend" falsify --out "$dir" --shard 1/3 --jobs 2
    if [ "$rounds" = 2 ]; then  # a task run again finds its file and runs nothing
      expect_exit 0 "$dir.task.log" "$mend" falsify --out "$dir" --shard 1/3
      grep -q "^already written: $dir/shards/1/1-of-3.jsonl" "$dir.task.log" ||
        { cat "$dir.task.log"; fail "a shard task run twice ran again"; }
    fi
    code=0
    "$mend" falsify --resume --shards 3 --no-pictures --out "$dir" > "$dir.coordinator.log" 2>&1 ||
      code=$?
    [ "$code" = 0 ] && break
    [ "$code" = 75 ] || { cat "$dir.coordinator.log"; fail "the coordinator exited $code"; }
    grep -q "^waiting: iteration $rounds " "$dir.coordinator.log" ||
      { cat "$dir.coordinator.log"; fail "the coordinator does not wait for iteration $rounds"; }
  done
  [ ! -e "$dir/shards" ] || fail "$dir/shards is left after the search ended: $(ls -R "$dir/shards")"
  echo "  $rounds iterations, each 3 shard tasks"
}

for method in ce ams; do
  flags=(--config "$config" --method "$method" --seed 2 --no-pictures)
  if [ "$method" = ce ]; then
    flags+=(--budget 60 --ce-samples 20)
  else
    flags+=(--budget 40 --particles 10)
  fi
  echo "$method: unsharded"
  expect_exit 0 "$work/$method-whole.log" "$mend" falsify "${flags[@]}" --jobs 2 \
    --out "$work/$method-whole"
  echo "$method: sharded"
  sharded "$method-sharded" "${flags[@]}"
  same_files "$work/$method-whole" "$work/$method-sharded"
done

echo "refusals"
dir=$work/edited
expect_exit 75 "$work/edited.log" "$mend" falsify --config "$config" --method ce --budget 40 \
  --ce-samples 20 --seed 3 --no-pictures --shards 2 --out "$dir"
expect_exit 0 "$work/edited.log" "$mend" falsify --out "$dir" --shard 0/2
expect_exit 0 "$work/edited.log" "$mend" falsify --out "$dir" --shard 1/2
# trial 2's world moved: line 2 of shard 0's file
python3 - "$dir/shards/0/0-of-2.jsonl" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
line = json.loads(lines[1])
key = sorted(line["latent"])[0]
line["latent"][key] += 0.5
lines[1] = json.dumps(line)
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
expect_exit 2 "$work/edited.log" "$mend" falsify --resume --shards 2 --out "$dir"
grep -q "$dir/shards/0/0-of-2.jsonl:2: not the world this search proposes for trial 2" \
  "$work/edited.log" || { cat "$work/edited.log"; fail "the edited shard file is not named"; }
[ ! -e "$dir/falsify.jsonl" ] || fail "an edited shard reached falsify.jsonl"
expect_exit 2 "$work/flag.log" "$mend" falsify --out "$dir" --shard 0/2 --budget 5
grep -q "drop --budget" "$work/flag.log" || { cat "$work/flag.log"; fail "--budget with --shard"; }
expect_exit 2 "$work/range.log" "$mend" falsify --out "$dir" --shard 2/2
grep -q "expected I/N with 0 <= I < N" "$work/range.log" || { cat "$work/range.log"; fail "--shard 2/2"; }
expect_exit 2 "$work/both.log" "$mend" falsify --out "$dir" --shard 0/2 --shards 2
grep -q "give one" "$work/both.log" || { cat "$work/both.log"; fail "--shard with --shards"; }
expect_exit 2 "$work/replay.log" "$mend" falsify --out "$dir" --shard 0/2 --replay 0
grep -q "drop --shard and --shards" "$work/replay.log" || { cat "$work/replay.log"; fail "--replay with --shard"; }
echo "  an edited shard file, --budget, 2/2, --shards and --replay with --shard: exit 2 with the reason"

echo "an interrupted shard task"
rm -f "$dir/shards/0/0-of-2.jsonl"
"$mend" falsify --out "$dir" --shard 0/2 --jobs 1 > "$work/int.log" 2>&1 &
pid=$!
sleep 1.5
kill -INT "$pid" 2>/dev/null || true
code=0
wait "$pid" || code=$?
case "$code" in
  130) [ ! -e "$dir/shards/0/0-of-2.jsonl" ] || fail "an interrupted shard task wrote its file" ;;
  0) echo "  (it finished before the signal)" ;;
  *) cat "$work/int.log"; fail "an interrupted shard task exited $code" ;;
esac
echo "  exit $code, no half file"

echo "the same search resumed unsharded"
expect_exit 0 "$work/unsharded.log" "$mend" falsify --resume --no-pictures --out "$dir"
[ ! -e "$dir/shards" ] || fail "an unsharded resume left the tasks' files: $(ls -R "$dir/shards")"
echo "  ran the iterations itself and removed the shard files the tasks had left"
echo PASS
