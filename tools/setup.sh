#!/usr/bin/env bash
# tools/setup.sh: install what mend needs from Debian 12 when it is missing, then configure and
# build in Release. Idempotent and non-interactive; run it as root (or with sudo available).
#
#   tools/setup.sh                 install missing packages, build into build/
#   tools/setup.sh --gl egl        build with the EGL (surfaceless) off-screen backend
#   tools/setup.sh --no-install    only configure and build
#   tools/setup.sh --build-dir B   build somewhere else
#   tools/setup.sh --jobs N        build with N jobs (default: the number of cores)
#   tools/setup.sh --sanitize      also build build-san/ (clang): the test suite with ASan and
#                                  UBSan, and the libFuzzer targets (ctest --test-dir build-san)
#   tools/setup.sh --fuzz          the same as --sanitize (the fuzz targets live in build-san/)
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$here/build"
gl=OSMESA
install=1
sanitize=0
jobs=$(nproc 2>/dev/null || echo 2)

die() { echo "setup.sh: error: $*" >&2; exit 1; }

while [ $# -gt 0 ]; do
  case "$1" in
    --gl) [ $# -ge 2 ] || die "--gl needs osmesa or egl"; gl=$(echo "$2" | tr a-z A-Z); shift 2 ;;
    --no-install) install=0; shift ;;
    --sanitize|--fuzz) sanitize=1; shift ;;
    --build-dir) [ $# -ge 2 ] || die "--build-dir needs a directory"; build_dir=$2; shift 2 ;;
    --jobs) [ $# -ge 2 ] || die "--jobs needs a number"; jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/p}' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done
case "$gl" in OSMESA|EGL) ;; *) die "--gl must be osmesa or egl, not '$gl'" ;; esac

# Debian 12 packages (shared/docs/platform.md lists what each is for)
packages=(
  build-essential cmake ninja-build pkg-config
  libmujoco-dev libgl-dev libopengl-dev libegl-dev libqhull-dev
  libosmesa6-dev libopencv-dev libeigen3-dev
  libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  graphviz chromium slurm-wlm munge time
  clang libclang-rt-14-dev
  python3 python3-jsonschema
)

if [ "$install" = 1 ]; then
  command -v dpkg-query >/dev/null || die "dpkg-query not found: this script expects Debian 12"
  missing=()
  for p in "${packages[@]}"; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    [ "$status" = "install ok installed" ] || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup.sh: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
    if [ "$(id -u)" = 0 ]; then
      sudo=()
    elif command -v sudo >/dev/null; then
      sudo=(sudo)
    else
      die "packages missing (${missing[*]}) and not root; rerun as root or install them"
    fi
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -q || die "apt-get update failed (network or apt sources?)"
    "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" \
      || die "apt-get install failed for: ${missing[*]}"
  else
    echo "setup.sh: all ${#packages[@]} Debian packages already installed"
  fi
fi

command -v cmake >/dev/null || die "cmake not found (install the 'cmake' package)"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# an existing build dir made with another generator cannot be reused
if [ -f "$build_dir/CMakeCache.txt" ] && [ ${#generator[@]} -gt 0 ] \
   && ! grep -q "CMAKE_GENERATOR:INTERNAL=Ninja" "$build_dir/CMakeCache.txt"; then
  generator=()
fi
echo "setup.sh: configuring $build_dir (Release, GL backend $gl)"
cmake -S "$here" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DMEND_GL_BACKEND="$gl" >/dev/null || die "CMake configuration failed (see above)"
echo "setup.sh: building with $jobs jobs"
cmake --build "$build_dir" -j "$jobs" || die "the build failed (see above)"
echo "setup.sh: done; the mend binary is $build_dir/tools/mend"

if [ "$sanitize" = 1 ]; then
  command -v clang++ >/dev/null || die "clang++ not found (install the 'clang' package)"
  # one clang build for both: the test suite under ASan and UBSan, and the libFuzzer targets
  san_dir="$here/build-san"
  san_generator=("${generator[@]}")
  if [ -f "$san_dir/CMakeCache.txt" ] && [ ${#san_generator[@]} -gt 0 ] \
     && ! grep -q "CMAKE_GENERATOR:INTERNAL=Ninja" "$san_dir/CMakeCache.txt"; then
    san_generator=()
  fi
  echo "setup.sh: configuring $san_dir (clang, ASan and UBSan, libFuzzer targets, GL backend $gl)"
  CC=clang CXX=clang++ cmake -S "$here" -B "$san_dir" "${san_generator[@]}" \
    -DCMAKE_BUILD_TYPE=Release -DMEND_SANITIZE=ON -DMEND_FUZZ=ON -DMEND_BUILD_BENCH=OFF \
    -DMEND_GL_BACKEND="$gl" >/dev/null || die "CMake configuration of build-san failed (see above)"
  cmake --build "$san_dir" -j "$jobs" || die "the sanitizer build failed (see above)"
  echo "setup.sh: sanitizer build in $san_dir (ctest --test-dir $san_dir -LE 'slurm|heavy';"
  echo "setup.sh: its fuzz targets alone: ctest --test-dir $san_dir -L fuzz)"
fi
