# Shared by the CLI test scripts: `. common.sh "$@"` sets parkrl, src, a
# temporary folder removed at exit, and fail=0.
# expect_error NAME WANT ARGS...: `parkrl ARGS --out tmp/out_NAME` must exit 2
# with exactly the line WANT on stderr and leave no output folder.
set -u
parkrl=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect_error() {
  local name=$1 want=$2
  shift 2
  local err
  err=$("$parkrl" "$@" --out "$tmp/out_$name" 2>&1 >/dev/null)
  local code=$?
  if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL $name: exit $code, got '$err' want '$want'"; fail=1; fi
  if [[ -e "$tmp/out_$name" ]]; then echo "FAIL $name: output left"; fail=1; fi
}
