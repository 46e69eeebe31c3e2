#!/usr/bin/env bash
# The README's test command: install what is missing, build, run ctest.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/build.sh"
. "$root/tools/setup.sh"
cd "${PARKRL_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j 2 --timeout 600 "$@"
