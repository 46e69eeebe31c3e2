#!/usr/bin/env bash
# Debian's python3 with the build tree's parkrl package importable
# (docs/python.md): builds first when the package is not there yet.
#   tools/python.sh [python arguments]   e.g. tools/python.sh examples/ppo_torch.py
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${PARKRL_BUILD_DIR:-$root/build}
if ! compgen -G "$build_dir/python/parkrl/_core*.so" >/dev/null; then
  "$root/tools/build.sh" >&2
fi
. "$root/tools/setup.sh"
export PYTHONPATH="$build_dir/python${PYTHONPATH:+:$PYTHONPATH}"
exec /usr/bin/python3 "$@"
