#!/usr/bin/env bash
# The wall between belief and truth, enforced (design.md section 1): no file of core/ or
# recovery/ includes MuJoCo, OpenCV, GL, or a header of sim/, render/ or tools/; no file of
# sim/ includes recovery/. And the layers of the experiment layer (tools/campaign/README.md):
# each sub-folder of tools/campaign/ includes only the sub-folders and parts below it (so no
# cycle between them), and io/, config/, summary/ and report/ no MuJoCo, OpenCV, GL, sim/,
# render/ or recovery/ header. Prints every breach as FILE:LINE: the include, and exits 1 if
# any.
#   include_wall.sh ROOT        check the tree at ROOT
#   include_wall.sh --self-test check that a breach planted in a scratch tree is found
set -euo pipefail

# Lists the includes of the C++ files under $1/$2 that match the extended regex $3.
breaches() {
  local root=$1 folder=$2 pattern=$3
  [[ -d $root/$folder ]] || return 0
  (cd "$root" && grep -rnE --include='*.h' --include='*.cc' --include='*.cpp' \
    "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($pattern)" "$folder") || true
}

# What each sub-folder of tools/campaign/ may include besides itself: the other sub-folders
# and the parts of the repository below it. Anything else of tools/, core/, recovery/, sim/,
# render/ (and, where render/ is not allowed, MuJoCo, OpenCV and GL) is a breach.
readonly -A kCampaignLayers=(
  [io]='core'
  [config]='core'
  [summary]='config core'
  [report]='io summary config core'
  [trial]='config io core recovery sim'
  [records]='trial config io core recovery sim'
  [external]='records trial config io core recovery sim'
  [pictures]='io core recovery sim render'
  [runner]='external records pictures report summary trial config io core recovery sim render'
  [discovery]='runner records trial config io core recovery sim render'
  [falsify]='runner external records pictures report summary trial config io core recovery sim render'
  [learning]='discovery summary config core recovery'
)

# The includes of tools/campaign/$2 under $1 that its layer does not allow.
layer_breaches() {
  local root=$1 layer=$2 allowed=() part
  for part in ${kCampaignLayers[$layer]} "$layer"; do
    case $part in
      core|recovery|sim|render) allowed+=("$part/") ;;
      *) allowed+=("tools/campaign/$part/") ;;
    esac
  done
  local graphics='mujoco/|mujoco\.h|opencv|GL/|EGL/|GLES|GLFW|osmesa'
  [[ " ${kCampaignLayers[$layer]} " == *" sim "* ]] && graphics='GL/|EGL/|GLES|GLFW|osmesa'
  [[ " ${kCampaignLayers[$layer]} " == *" render "* ]] && graphics='^$'
  breaches "$root" "tools/campaign/$layer" "core/|recovery/|sim/|render/|tools/|$graphics" |
    while IFS= read -r hit; do
      local include=${hit#*include}
      include=${include#*[<\"]}
      local ok=0 prefix
      for prefix in "${allowed[@]}"; do [[ $include == "$prefix"* ]] && ok=1; done
      [[ $ok == 1 ]] || echo "$hit"
    done
}

check() {
  local root=$1
  local outside='mujoco/|mujoco\.h|opencv|GL/|EGL/|GLES|GLFW|osmesa|sim/|render/|tools/'
  local found layer
  found=$(breaches "$root" core "$outside"; breaches "$root" recovery "$outside";
          breaches "$root" sim 'recovery/'
          for layer in "${!kCampaignLayers[@]}"; do layer_breaches "$root" "$layer"; done)
  if [[ -n $found ]]; then
    echo "include_wall: these includes break the wall between belief and truth, or the" \
         "layers of tools/campaign/:" >&2
    echo "$found" >&2
    return 1
  fi
  echo "include_wall: core/ and recovery/ include no MuJoCo, OpenCV, GL, sim/, render/ or" \
       "tools/ header; sim/ no recovery/ header; each tools/campaign/ layer only those below it"
}

self_test() {
  local scratch
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' RETURN
  mkdir -p "$scratch/core/kb" "$scratch/recovery" "$scratch/sim/units"
  local layer
  for layer in "${!kCampaignLayers[@]}"; do mkdir -p "$scratch/tools/campaign/$layer"; done
  echo '#include "core/kb/sexpr.h"' > "$scratch/core/kb/ok.cc"
  printf '%s\n' '#include "tools/campaign/summary/statistics.h"' '#include "core/text_file.h"' \
    > "$scratch/tools/campaign/report/ok.cc"
  printf '%s\n' '#include "tools/campaign/runner/indexed_runner.h"' '#include <mujoco/mujoco.h>' \
    '#include "render/gl_context.h"' > "$scratch/tools/campaign/discovery/ok.cc"
  check "$scratch" > /dev/null || { echo "self-test: a clean tree was refused" >&2; return 1; }
  local planted
  for planted in 'core/kb/a.cc:#include <mujoco/mujoco.h>' \
                 'core/kb/b.h:  #  include <opencv2/core.hpp>' \
                 'recovery/c.cc:#include "sim/physics/world.h"' \
                 'recovery/d.cc:#include "render/gl_context.h"' \
                 'core/kb/e.cc:#include "tools/campaign/records/trial_record.h"' \
                 'recovery/f.cc:#include <GL/osmesa.h>' \
                 'sim/units/g.cc:#include "recovery/decider.h"' \
                 'tools/campaign/report/h.cc:#include "sim/physics/world.h"' \
                 'tools/campaign/summary/i.h:#include "render/image_io.h"' \
                 'tools/campaign/report/j.cc:#include "recovery/policy.h"' \
                 'tools/campaign/config/k.cc:#include <mujoco/mujoco.h>' \
                 'tools/campaign/io/l.cc:#include <opencv2/core.hpp>' \
                 'tools/campaign/trial/m.cc:#include "tools/campaign/records/trial_record.h"' \
                 'tools/campaign/runner/n.cc:#include "tools/campaign/discovery/outcome_discovery.h"' \
                 'tools/campaign/records/o.cc:#include "render/camera_renderer.h"' \
                 'tools/campaign/summary/p.cc:#include "tools/cli/option_checks.h"'; do
    local file=${planted%%:*} line=${planted#*:}
    echo "$line" > "$scratch/$file"
    if check "$scratch" 2> /dev/null > /dev/null; then
      echo "self-test: the breach '$line' in $file was not found" >&2
      return 1
    fi
    rm "$scratch/$file"
  done
  echo "include_wall: self-test passed (16 planted breaches found, a clean tree accepted)"
}

if [[ ${1:-} == --self-test ]]; then self_test; else check "${1:?usage: include_wall.sh ROOT}"; fi
