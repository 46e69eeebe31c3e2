#!/usr/bin/env bash
# Configures and builds parkrl (Release, ccache when present) into build/.
#   tools/build.sh [--sanitize]
# --sanitize: AddressSanitizer + UndefinedBehaviorSanitizer (-O1, frame
# pointers, any UB report fatal) into build-sanitize/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/tools/setup.sh"
build_dir=${PARKRL_BUILD_DIR:-$root/build}
flags=()
if [[ ${1:-} == --sanitize ]]; then
  build_dir=${PARKRL_SANITIZE_BUILD_DIR:-$root/build-sanitize}
  san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1"
  flags=(-DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_CXX_FLAGS="$san" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
         -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
         # An instrumented extension module cannot load into an uninstrumented python3.
         -DPARKRL_PYTHON=OFF)
fi
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths under the checkout hash as relative ones: a fresh clone elsewhere (CI) hits the cache.
  export CCACHE_BASEDIR="$root"
fi
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "${flags[@]}" >/dev/null
# Two cores and heavy headers (OpenCV, libsumo): two jobs keep memory modest.
cmake --build "$build_dir" -j "${PARKRL_JOBS:-2}"
