#!/usr/bin/env bash
# tools/lib/artefacts.sh, the scripts' one reader of metrics.json and
# progress.csv: numbers by key, columns by the header's name (not by
# position), the first and last logged rows, and a missing file, key,
# column or row as an error that names it, status 2.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
. "$src/tools/lib/artefacts.sh"
# check NAME GOT WANT
check() { if [[ "$2" != "$3" ]]; then echo "FAIL $1: got '$2' want '$3'"; fail=1; fi; }
printf '{\n "format": "parkrl.metrics.v1",\n "success_rate": 0.975,\n "collision_rate": 0,\n "steps_per_episode": 111.4,\n "deterministic": true\n}\n' >"$tmp/metrics.json"
check metric "$(metric "$tmp/metrics.json" steps_per_episode)" 111.4
check metric_percent "$(metric_percent "$tmp/metrics.json" success_rate)" 98
check metric_zero "$(metric_percent "$tmp/metrics.json" collision_rate)" 0
# A column moved: found by its name all the same.
printf 'step,wall_s,success_rate,success_bay\n4096,10.5,0.25,0.04\n8192,20.0,0.5,0.11\n12288,31.0,0.75,0.24\n' >"$tmp/progress.csv"
check first "$(progress_percent "$tmp/progress.csv" success_bay 1)" 4
check last "$(progress_percent "$tmp/progress.csv" success_bay '$')" 24
check second "$(progress_column "$tmp/progress.csv" wall_s 2)" 20.0
check step "$(progress_column "$tmp/progress.csv" step '$')" 12288
# expect_fail NAME WANT CMD...: status 2 and exactly WANT on stderr.
expect_fail() {
  local name=$1 want=$2 err code
  shift 2
  err=$("$@" 2>&1 >/dev/null)
  code=$?
  if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL $name: exit $code, got '$err' want '$want'"; fail=1; fi
}
expect_fail no_key "metric: $tmp/metrics.json: no number at key 'success'" metric "$tmp/metrics.json" success
expect_fail not_number "metric: $tmp/metrics.json: no number at key 'deterministic'" metric "$tmp/metrics.json" deterministic
expect_fail no_file "metric: $tmp/none.json: [Errno 2] No such file or directory: '$tmp/none.json'" metric "$tmp/none.json" success_rate
expect_fail percent_no_key "metric: $tmp/metrics.json: no number at key 'x'" metric_percent "$tmp/metrics.json" x
expect_fail no_column "progress_column: $tmp/progress.csv: no column 'success_angled'" \
  progress_column "$tmp/progress.csv" success_angled '$'
expect_fail no_row "progress_column: $tmp/progress.csv: no row 9" progress_column "$tmp/progress.csv" step 9
expect_fail no_csv "progress_column: $tmp/none.csv: no such file" progress_column "$tmp/none.csv" step 1
head -1 "$tmp/progress.csv" >"$tmp/header_only.csv"
expect_fail header_only "progress_column: $tmp/header_only.csv: no row \$" progress_column "$tmp/header_only.csv" step '$'
printf '{"success_rate": 0.9' >"$tmp/cut.json"
got=$(metric "$tmp/cut.json" success_rate 2>&1)
code=$?
if [[ $code -ne 2 || "$got" != "metric: $tmp/cut.json: "* ]]; then echo "FAIL cut: exit $code, '$got'"; fail=1; fi
exit $fail
