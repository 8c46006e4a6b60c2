#!/bin/bash
# The planted region's nominal probability, computed: runs bench/campaigns/falsify-planted.toml
# with its rock friction swept over a grid around the slide-out threshold (PER trials at each
# value, the rest of the world drawn as the config says), measures P(fail | friction) under
# mend, and integrates it against the nominal N(0.61, 0.1) density clipped to [0.2, 1]
# (linear between grid points; below the grid the lowest point's rate, above it 0, checked by
# the grid's top values all succeeding). Prints the curve and the probability with a 95%
# interval from the curve's binomial counts.
#   bench/falsify/planted_threshold.sh [MEND] [OUT] [PER]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mend=${1:-$root/build/tools/mend}
out=${2:-planted-threshold}
per=${3:-40}
values=(0.20 0.25 0.28 0.30 0.31 0.315 0.32 0.3225 0.325 0.3275 0.33 0.3325 0.335 0.34 0.345 0.35 0.36)
mkdir -p "$out"
list=$(IFS=,; echo "${values[*]}")
sed "s/^trials = .*/trials = $((per * ${#values[@]}))/" "$root/bench/campaigns/falsify-planted.toml" \
  > "$out/threshold.toml"
printf '\n[sweep]\nkey = "rock.friction"\nvalues = [%s]\n' "$list" >> "$out/threshold.toml"
"$mend" campaign --config "$out/threshold.toml" --policy mend --no-pictures --seed 101 \
  --out "$out/campaign" > "$out/campaign.log"
python3 "$here/planted_probability.py" "$out/campaign/results.jsonl"
