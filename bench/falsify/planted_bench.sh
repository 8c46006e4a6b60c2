#!/bin/bash
# The planted-region benchmark: `mend falsify` by ce, ams and mc on
# bench/campaigns/falsify-planted.toml, at a budget of BUDGET trials, for seeds 1..SEEDS; then
# planted_summary.py: in how many seeds each method found the planted region, and how often its
# interval covers the computed probability (planted_threshold.sh). Without pictures (the search
# is what is measured). Each run takes about a minute on 2 cores. SEEDS is a count N (seeds
# 1..N) or a range A-B (seeds A..B: 11-20 are the held-out seeds, never looked at while tuning).
#   bench/falsify/planted_bench.sh [MEND] [OUT] [SEEDS] [BUDGET] [COMPUTED_P]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mend=${1:-$root/build/tools/mend}
out=${2:-planted-bench}
seeds=${3:-10}
budget=${4:-600}
computed=${5:-0.00244}
if [[ $seeds =~ ^([0-9]+)-([0-9]+)$ ]]; then
  first=${BASH_REMATCH[1]} last=${BASH_REMATCH[2]}
elif [[ $seeds =~ ^[0-9]+$ ]]; then
  first=1 last=$seeds
else
  echo "planted_bench.sh: SEEDS=$seeds is neither a count nor a range A-B" >&2; exit 2
fi
mkdir -p "$out"
for seed in $(seq "$first" "$last"); do
  for method in ce ams mc; do
    dir="$out/$method-$seed"
    [ -f "$dir/modes.json" ] && continue
    rm -rf "$dir"
    "$mend" falsify --config "$root/bench/campaigns/falsify-planted.toml" --method "$method" \
      --budget "$budget" --seed "$seed" --no-pictures --out "$dir" > "$dir.log" 2>&1
  done
done
python3 "$here/planted_summary.py" "$out" "$computed"
