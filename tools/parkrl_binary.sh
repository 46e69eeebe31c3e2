# Sourced by the reproduction scripts: builds parkrl unless $PARKRL names a
# binary already, installs what is missing (tools/setup.sh), and leaves the
# shell in the repository root with $PARKRL set. Needs $root.
if [[ -z "${PARKRL:-}" ]]; then
  "$root/tools/build.sh"
  PARKRL="${PARKRL_BUILD_DIR:-$root/build}/src/cli/parkrl"
fi
. "$root/tools/setup.sh"
cd "$root"
