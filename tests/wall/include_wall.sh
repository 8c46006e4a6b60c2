#!/usr/bin/env bash
# The wall between belief and truth, enforced (design.md section 1): no file of core/ or
# recovery/ includes MuJoCo, OpenCV, GL, or a header of sim/, render/ or tools/; no file of
# sim/ includes recovery/. Prints every breach as FILE:LINE: the include, and exits 1 if any.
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

check() {
  local root=$1
  local outside='mujoco/|mujoco\.h|opencv|GL/|EGL/|GLES|GLFW|osmesa|sim/|render/|tools/'
  local found
  found=$(breaches "$root" core "$outside"; breaches "$root" recovery "$outside";
          breaches "$root" sim 'recovery/')
  if [[ -n $found ]]; then
    echo "include_wall: these includes break the wall between belief and truth:" >&2
    echo "$found" >&2
    return 1
  fi
  echo "include_wall: core/ and recovery/ include no MuJoCo, OpenCV, GL, sim/, render/ or" \
       "tools/ header; sim/ no recovery/ header"
}

self_test() {
  local scratch
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' RETURN
  mkdir -p "$scratch/core/kb" "$scratch/recovery" "$scratch/sim/units"
  echo '#include "core/kb/sexpr.h"' > "$scratch/core/kb/ok.cc"
  check "$scratch" > /dev/null || { echo "self-test: a clean tree was refused" >&2; return 1; }
  local planted
  for planted in 'core/kb/a.cc:#include <mujoco/mujoco.h>' \
                 'core/kb/b.h:  #  include <opencv2/core.hpp>' \
                 'recovery/c.cc:#include "sim/physics/world.h"' \
                 'recovery/d.cc:#include "render/gl_context.h"' \
                 'core/kb/e.cc:#include "tools/campaign/trial_record.h"' \
                 'recovery/f.cc:#include <GL/osmesa.h>' \
                 'sim/units/g.cc:#include "recovery/decider.h"'; do
    local file=${planted%%:*} line=${planted#*:}
    echo "$line" > "$scratch/$file"
    if check "$scratch" 2> /dev/null > /dev/null; then
      echo "self-test: the breach '$line' in $file was not found" >&2
      return 1
    fi
    rm "$scratch/$file"
  done
  echo "include_wall: self-test passed (7 planted breaches found, a clean tree accepted)"
}

if [[ ${1:-} == --self-test ]]; then self_test; else check "${1:?usage: include_wall.sh ROOT}"; fi
