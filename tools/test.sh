#!/usr/bin/env bash
# The README's test command: install what is missing, build, run ctest.
#   tools/test.sh [--sanitize] [ctest options]
# --sanitize: the whole suite built with AddressSanitizer and
# UndefinedBehaviorSanitizer (tools/build.sh --sanitize); any report fails
# its test. Leak checking is off: OpenMPI and libsumo keep allocations
# until exit by design.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${PARKRL_BUILD_DIR:-$root/build}
if [[ ${1:-} == --sanitize ]]; then
  shift
  "$root/tools/build.sh" --sanitize
  build_dir=${PARKRL_SANITIZE_BUILD_DIR:-$root/build-sanitize}
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  "$root/tools/build.sh"
fi
. "$root/tools/setup.sh"
cd "$build_dir"
ctest --output-on-failure -j 2 --timeout 900 "$@"
