# Readers of a run's artefacts for the scripts in tools/ (sourced, not run):
# metrics.json (parkrl eval's and drive's format) and progress.csv (parkrl
# train's, its columns found by the header's names, never by position). One
# reader for every script, so that a format change is made in one place. A
# missing file, key or column is an error that names them, status 2.

# metric FILE KEY: a top-level number of a metrics.json, as written.
metric() {
  python3 - "$1" "$2" <<'PY'
import json, sys
path, key = sys.argv[1], sys.argv[2]
try:
    with open(path) as f:
        m = json.load(f)
except (OSError, ValueError) as e:
    sys.exit(f"metric: {path}: {e}")
if not isinstance(m, dict) or not isinstance(m.get(key), (int, float)) or isinstance(m.get(key), bool):
    sys.exit(f"metric: {path}: no number at key '{key}'")
print(m[key])
PY
  local code=$?
  ((code == 0)) || return 2
}

# percent X: X (a rate in [0, 1]) in % with no decimals.
percent() { awk -v x="$1" 'BEGIN { printf "%.0f", 100 * x }'; }

# metric_percent FILE KEY: a rate of a metrics.json in % with no decimals.
metric_percent() {
  local v
  v=$(metric "$1" "$2") || return 2
  percent "$v"
}

# progress_column CSV NAME ROW: the column NAME of progress.csv at logged row
# ROW (1: the first logged window, $: the last), as written.
progress_column() {
  [[ -f $1 && -r $1 ]] || { echo "progress_column: $1: no such file" >&2; return 2; }
  awk -F, -v name="$2" -v row="$3" -v file="$1" '
    NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i
              if (!c) { printf "progress_column: %s: no column '\''%s'\''\n", file, name > "/dev/stderr"; bad = 1; exit 2 }
              next }
    row == NR - 1 { v = $c; found = 1 }
    { last = $c }
    END {
      if (bad) exit 2
      if (NR < 2 || (row != "$" && !found)) { printf "progress_column: %s: no row %s\n", file, row > "/dev/stderr"; exit 2 }
      print (row == "$" ? last : v)
    }' "$1" || return 2
}

# progress_percent CSV NAME ROW: a rate column of progress.csv in % with no decimals.
progress_percent() {
  local v
  v=$(progress_column "$1" "$2" "$3") || return 2
  percent "$v"
}
