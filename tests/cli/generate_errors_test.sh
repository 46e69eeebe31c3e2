#!/usr/bin/env bash
# Each bad input: exit status 2, a one-line error naming file and line/key,
# and no output folder (nor a staging folder) left behind.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
expect() {  # expect <name> <expected error line> <parkrl args...>
  local name=$1 want=$2
  shift 2
  local out="$tmp/out_$name"
  local err
  err=$("$parkrl" generate "$@" --out "$out" 2>&1 >/dev/null)
  local code=$?
  if [[ $code -ne 2 ]]; then echo "FAIL $name: exit $code, want 2 ($err)"; fail=1; fi
  if [[ $(printf '%s\n' "$err" | wc -l) -ne 1 ]]; then echo "FAIL $name: not one line: $err"; fail=1; fi
  if [[ "$err" != "$want" ]]; then echo "FAIL $name: got '$err' want '$want'"; fail=1; fi
  if ls -A "$tmp" | grep -q "out_$name"; then echo "FAIL $name: partial output left"; fail=1; fi
}
mkdir -p "$tmp/lot"
cp "$src/sumo_net/bay/bay.net.xml" "$tmp/lot/"
printf 'lot: {dir: lot}\n' > "$tmp/ok.yaml"

expect missing_file "parkrl: error: $tmp/none.yaml: cannot open file: No such file or directory" --scenario "$tmp/none.yaml"

printf '<additional>\n  <parkingArea id="pa" lane="aisle_e_0" roadsideCapacity="3">\n</additional>\n' > "$tmp/lot/bay.add.xml"
expect malformed_xml "parkrl: error: $tmp/lot/bay.add.xml:3: malformed XML: Start-end tags mismatch" --scenario "$tmp/ok.yaml"

printf '<additional>\n  <parkingArea id="pa" lane="nolane_0" roadsideCapacity="3"/>\n</additional>\n' > "$tmp/lot/bay.add.xml"
expect unknown_lane "parkrl: error: $tmp/lot/bay.add.xml:2: <parkingArea>: parkingArea 'pa' is on unknown lane 'nolane_0'" --scenario "$tmp/ok.yaml"

printf '<additional>\n  <parkingArea id="pa" lane="aisle_e_0" roadsideCapacity="0"/>\n</additional>\n' > "$tmp/lot/bay.add.xml"
expect zero_capacity "parkrl: error: $tmp/lot/bay.add.xml:2: <parkingArea>: parkingArea 'pa' has capacity 0 (roadsideCapacity 0 and no <space>)" --scenario "$tmp/ok.yaml"

# One number must not ask for unbounded work (this took > 3 GB).
printf '<additional>\n  <parkingArea id="pa" lane="aisle_e_0" roadsideCapacity="2147483647"/>\n</additional>\n' > "$tmp/lot/bay.add.xml"
expect huge_capacity "parkrl: error: $tmp/lot/bay.add.xml:2: <parkingArea>: attribute 'roadsideCapacity' is 2147483647, beyond the bound of 10000 (docs/input_limits.md)" --scenario "$tmp/ok.yaml"
printf '<additional>\n  <parkingArea id="p\xff" lane="aisle_e_0" roadsideCapacity="2"/>\n</additional>\n' > "$tmp/lot/bay.add.xml"
expect non_utf8_id "parkrl: error: $tmp/lot/bay.add.xml:2: <parkingArea>: attribute 'id' is not valid UTF-8 text" --scenario "$tmp/ok.yaml"
printf 'lot: {dir: %s/sumo_net/bay}\nobstacles: {count: 1e9}\n' "$src" > "$tmp/obstacles.yaml"
expect many_obstacles "parkrl: error: $tmp/obstacles.yaml:2: key 'obstacles.count': must be in [0, 1000] (docs/input_limits.md), found 1000000000" --scenario "$tmp/obstacles.yaml"

printf 'lot: {dir: %s/sumo_net/bay}\nocupancy: {source: random}\n' "$src" > "$tmp/key.yaml"
expect unknown_key "parkrl: error: $tmp/key.yaml:2: key 'ocupancy': is not a known key" --scenario "$tmp/key.yaml"

printf 'lot: {dir: %s/sumo_net/bay}\nocCupancy: 1\n' "$src" | sed 's/ocCupancy: 1/occupancy: {probability: high}/' > "$tmp/type.yaml"
expect wrong_type "parkrl: error: $tmp/type.yaml:2: key 'occupancy.probability': must be a number, found 'high'" --scenario "$tmp/type.yaml"

printf 'lot: {dir: %s/sumo_net/bay}\noccupancy: {source: random, count: 40}\n' "$src" > "$tmp/full.yaml"
expect no_free_slot "parkrl: error: $tmp/full.yaml:2: key 'occupancy.count': at least 40 parked cars leave no free slot (lot 'bay' has 40 slots)" --scenario "$tmp/full.yaml"

printf 'lot: {dir: %s/sumo_net/bay}\nvehicle: truck\n' "$src" > "$tmp/truck.yaml"
expect unknown_vehicle "parkrl: error: $tmp/truck.yaml:2: key 'vehicle': unknown preset 'truck' (known: rarlap, passenger)" --scenario "$tmp/truck.yaml"

# An existing folder is never overwritten without --overwrite.
mkdir -p "$tmp/keep" && echo precious > "$tmp/keep/file"
err=$("$parkrl" generate --scenario "$src/scenarios/bay.yaml" --count 1 --out "$tmp/keep" 2>&1 >/dev/null)
if [[ $? -ne 2 || "$(cat "$tmp/keep/file")" != precious ]]; then echo "FAIL existing folder: $err"; fail=1; fi

# An output path that cannot be written: a file where a folder should be,
# a folder where a file should be.
echo file > "$tmp/afile"
err=$("$parkrl" generate --scenario "$src/scenarios/bay.yaml" --count 1 --out "$tmp/afile/sub" 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/afile: cannot create directories: Not a directory"
if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL out under a file: exit $code '$err' want '$want'"; fail=1; fi
mkdir -p "$tmp/adir"
err=$("$parkrl" scan --scenario "$src/scenarios/bay.yaml" --pcd "$tmp/adir" 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/adir: cannot replace file: Is a directory"
if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL pcd on a folder: exit $code '$err' want '$want'"; fail=1; fi
if ls -A "$tmp" | grep -q "adir.tmp"; then echo "FAIL pcd on a folder: temporary left: $(ls -A "$tmp")"; fail=1; fi

# SIGTERM, SIGHUP, SIGQUIT and SIGPIPE (a reader of stdout that closed)
# remove the staging folder; one left by a killed process is swept by the
# next run with the same --out. A script's background job starts with
# SIGINT and SIGQUIT ignored (which parkrl keeps), so env gives them back
# their default; SIGQUIT's core dump is not wanted here.
ulimit -c 0
for sig in TERM HUP QUIT PIPE INT; do
  env --default-signal "$parkrl" generate --scenario "$src/scenarios/bay.yaml" --count 100000 --out "$tmp/out_sig$sig" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 50); do [[ -d "$tmp/.out_sig$sig.tmp-$pid" ]] && break; sleep 0.1; done
  [[ -d "$tmp/.out_sig$sig.tmp-$pid" ]] || { echo "FAIL SIG$sig: no staging folder to test"; fail=1; }
  kill -$sig $pid
  wait $pid 2>/dev/null
  code=$?
  if ((code < 128)); then echo "FAIL SIG$sig: exit $code, want death by the signal"; fail=1; fi
  if ls -A "$tmp" | grep -q "out_sig$sig"; then echo "FAIL SIG$sig: staging left: $(ls -A "$tmp")"; fail=1; fi
done
dead=999999
while kill -0 $dead 2>/dev/null; do dead=$((dead + 1)); done
mkdir -p "$tmp/.out_sweep.tmp-$dead/part" "$tmp/.out_sweep.tmp-$dead.old"
"$parkrl" generate --scenario "$src/scenarios/bay.yaml" --count 1 --out "$tmp/out_sweep" >/dev/null 2>&1 || { echo "FAIL sweep: generate failed"; fail=1; }
if ls -A "$tmp" | grep -q "\.out_sweep"; then echo "FAIL sweep: stale staging left: $(ls -A "$tmp")"; fail=1; fi

if [[ $fail -eq 0 ]]; then echo "all generate error cases passed"; fi
exit $fail
