#!/usr/bin/env bash
# Configures and builds parkrl (Release, ccache when present) into build/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/tools/setup.sh"
build_dir=${PARKRL_BUILD_DIR:-$root/build}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
# Two cores and heavy headers (OpenCV, libsumo): two jobs keep memory modest.
cmake --build "$build_dir" -j "${PARKRL_JOBS:-2}"
