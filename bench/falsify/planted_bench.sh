#!/bin/bash
# The planted-region benchmark: `mend falsify` by ce, ams and mc on
# bench/campaigns/falsify-planted.toml, at a budget of BUDGET trials, for seeds 1..SEEDS; then
# planted_summary.py: in how many seeds each method found the planted region, and how often its
# interval covers the computed probability (planted_threshold.sh). Without pictures (the search
# is what is measured). Each run takes about a minute on 2 cores.
#   bench/falsify/planted_bench.sh [MEND] [OUT] [SEEDS] [BUDGET] [COMPUTED_P]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mend=${1:-$root/build/tools/mend}
out=${2:-planted-bench}
seeds=${3:-10}
budget=${4:-600}
computed=${5:-0.00244}
mkdir -p "$out"
for seed in $(seq 1 "$seeds"); do
  for method in ce ams mc; do
    dir="$out/$method-$seed"
    [ -f "$dir/modes.json" ] && continue
    rm -rf "$dir"
    "$mend" falsify --config "$root/bench/campaigns/falsify-planted.toml" --method "$method" \
      --budget "$budget" --seed "$seed" --no-pictures --out "$dir" > "$dir.log" 2>&1
  done
done
python3 "$here/planted_summary.py" "$out" "$computed"
