#!/bin/bash
# The standard campaign's comparison: `mend falsify` by ce, ams and mc under mend on
# bench/campaigns/standard.toml at a budget of BUDGET trials, for each of SEEDS; then
# standard_summary.py: the distinct recoverable failure modes each found and the rarest mode's
# probability with its interval. Seed 1's ce run keeps its pictures (the report's snapshots).
#   bench/falsify/standard_bench.sh [MEND] [OUT] [BUDGET] [SEEDS...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mend=${1:-$root/build/tools/mend}
out=${2:-standard-bench}
budget=${3:-600}
shift 3 || true
seeds=("${@:-1}")
mkdir -p "$out"
for seed in "${seeds[@]}"; do
  for method in ce ams mc; do
    dir="$out/$method-$seed"
    [ -f "$dir/modes.json" ] && continue
    rm -rf "$dir"
    pictures=--no-pictures
    [ "$method-$seed" = ce-1 ] && pictures=
    "$mend" falsify --config "$root/bench/campaigns/standard.toml" --policy mend \
      --method "$method" --budget "$budget" --seed "$seed" $pictures --out "$dir" > "$dir.log" 2>&1
  done
done
python3 "$here/standard_summary.py" "$out"
