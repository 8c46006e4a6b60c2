#!/usr/bin/env bash
# tools/report_picture.sh: a PNG of the first screen of a campaign's report (report.html), as
# headless Chromium shows it in a 1280x900 window: the picture in the top README.
#
#   tools/report_picture.sh [--campaign DIR] [--out FILE.png] [--mend BINARY]
#
#   --campaign DIR  a campaign directory holding report.html (e.g. the one
#                   `build/tools/mend campaign --out campaign` wrote). Without it, a small
#                   campaign is run into a temporary directory first:
#                   `mend campaign --trials 20 --seed 1 --no-pictures --out TMP`
#   --out FILE.png  where to write the picture (default: tools/campaign/report/report.png)
#   --mend BINARY   the mend binary for that small campaign (default: build/tools/mend)
#
# The README's picture is of the standard campaign: run it, then
#   tools/report_picture.sh --campaign campaign
# Needs chromium (tools/setup.sh installs it). Run from anywhere; relative paths start at the
# current directory, the defaults at the repository root. Exits 0 when the PNG was written,
# 2 on bad input, 1 when mend or chromium failed.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
campaign=
out=$root/tools/campaign/report/report.png
mend=$root/build/tools/mend
readonly width=1280 height=900

die() { echo "report_picture.sh: error: $*" >&2; exit "${2:-2}"; }
usage() { sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

while [ $# -gt 0 ]; do
  case "$1" in
    --campaign) [ $# -ge 2 ] || die "--campaign needs a directory"; campaign=$2; shift 2 ;;
    --out) [ $# -ge 2 ] || die "--out needs a file name"; out=$2; shift 2 ;;
    --mend) [ $# -ge 2 ] || die "--mend needs a binary"; mend=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done

[[ $out == *.png ]] || die "--out must name a .png file, not '$out'"
chromium=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chromium" ] || die "chromium is not installed (apt-get install chromium, or tools/setup.sh)" 1

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

if [ -z "$campaign" ]; then
  [ -x "$mend" ] || die "no --campaign given and no mend binary at $mend (build first: tools/setup.sh)"
  campaign=$scratch/campaign
  echo "report_picture.sh: running a 20-trial campaign (seed 1) into a temporary directory" >&2
  "$mend" campaign --trials 20 --seed 1 --no-pictures --out "$campaign" > "$scratch/mend.log" 2>&1 ||
    { cat "$scratch/mend.log" >&2; die "mend campaign failed (its output above)" 1; }
fi
[ -d "$campaign" ] || die "$campaign: not a directory"
report=$(cd "$campaign" && pwd)/report.html
[ -f "$report" ] || die "$campaign has no report.html (write it with: build/tools/mend report $campaign)"

out_dir=$(dirname "$out")
mkdir -p "$out_dir" || die "cannot create $out_dir" 1
out=$(cd "$out_dir" && pwd)/$(basename "$out")

# Chromium refuses to run as root without --no-sandbox; its profile goes in the scratch dir.
sandbox=()
[ "$(id -u)" = 0 ] && sandbox=(--no-sandbox)
shot=$scratch/report.png
if ! "$chromium" --headless "${sandbox[@]}" --disable-gpu --hide-scrollbars \
       --user-data-dir="$scratch/profile" --window-size="$width,$height" \
       --screenshot="$shot" "file://$report" > "$scratch/chromium.log" 2>&1 || [ ! -s "$shot" ]; then
  cat "$scratch/chromium.log" >&2
  die "chromium did not write the screenshot (its output above)" 1
fi
cp "$shot" "$out.tmp.$$" && mv -f "$out.tmp.$$" "$out" || die "cannot write $out" 1
echo "report_picture.sh: wrote $out (${width}x${height}, the first screen of $report)"
