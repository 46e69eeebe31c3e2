#!/usr/bin/env bash
# Runs libFuzzer targets on their seed corpus (tests/fuzz/corpus/TARGET):
#   tools/fuzz.sh TARGET|all [SECONDS=30]
# TARGET: sumo_readers | spec_yaml | scenario_json | checkpoint | run_file | cli_flags. Builds with
# clang-14 (ASan + UBSan + coverage) into build-fuzz/. A target fails on any
# exception other than InputError, a crash, a sanitizer report, a timeout of
# 10 s per input or 2 GB of memory: the input is saved as
# build-fuzz/crash-TARGET-* (reproduce: build-fuzz/tests/fuzz/fuzz_TARGET FILE),
# and once fixed it belongs in tests/fuzz/corpus/TARGET/ as a regression input.
# New inputs that reach new code stay in build-fuzz/corpus/TARGET/; run for
# hours with a large SECONDS and merge the useful ones into the seed corpus
# with `fuzz_TARGET -merge=1 tests/fuzz/corpus/TARGET build-fuzz/corpus/TARGET`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
target=${1:?usage: tools/fuzz.sh TARGET|all [SECONDS]}
seconds=${2:-30}
all=(sumo_readers spec_yaml scenario_json checkpoint run_file cli_flags)
if [[ $target == all ]]; then targets=("${all[@]}"); else targets=("$target"); fi
. "$root/tools/setup.sh"
build=${PARKRL_FUZZ_BUILD_DIR:-$root/build-fuzz}
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths under the checkout hash as relative ones: a fresh clone elsewhere (CI) hits the cache.
  export CCACHE_BASEDIR="$root"
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DPARKRL_FUZZ=ON -DBUILD_TESTING=OFF -DPARKRL_MPI=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j "${PARKRL_JOBS:-2}" --target "${targets[@]/#/fuzz_}"
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  mkdir -p "$work"
  echo "fuzz: $t for $seconds s on tests/fuzz/corpus/$t" >&2
  if ! "$build/tests/fuzz/fuzz_$t" "$work" "$root/tests/fuzz/corpus/$t" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$build/crash-$t-" -print_final_stats=1 2>"$build/fuzz_$t.log"; then
    echo "fuzz: $t FAILED (see $build/fuzz_$t.log and $build/crash-$t-*)" >&2
    tail -30 "$build/fuzz_$t.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz_$t.log" | tail -2 >&2
  fi
done
exit $status
