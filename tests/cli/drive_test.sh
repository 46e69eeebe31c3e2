#!/usr/bin/env bash
# parkrl drive: the scripted controller parks in the paper's scene and writes
# its episodes, the guide parks from the lane; bad flags fail with one line, exit status 2, and no folder.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cd "$src"
out=$("$parkrl" drive --controller scripted --scenario scenarios/rarlap.yaml --mode full --episodes 2 --out "$tmp/d")
code=$?
if [[ $code -ne 0 ]]; then echo "FAIL drive: exit $code"; fail=1; fi
if ! printf '%s\n' "$out" | grep -q '2/2 successes'; then echo "FAIL drive: not 2/2 successes: $out"; fail=1; fi
for f in episode_000.json episode_000.csv episode_000.png episode_001.png; do
  if [[ ! -s "$tmp/d/$f" ]]; then echo "FAIL drive: $f missing"; fail=1; fi
done
# The guide (the guided observation's route and its tracker) parks from the lane.
out=$("$parkrl" drive --controller guide --scenario scenarios/bay_easy.yaml --episodes 1 --out "$tmp/g")
if ! printf '%s\n' "$out" | grep -q '1/1 successes' || [[ ! -s "$tmp/g/planner.json" ]]; then
  echo "FAIL guide: $out"; fail=1
fi
expect_error guide_mode "parkrl: error: --controller guide drives the full mode (steering and signed speed), not --mode rarlap" \
  drive --controller guide --mode rarlap
expect_error controller "parkrl: error: --controller: unknown controller 'human' (known: scripted, planner, guide, replan, standstill, random)" drive --controller human
expect_error mode "parkrl: error: --mode: unknown mode 'fast' (known: rarlap, full)" drive --mode fast
expect_error reward "parkrl: error: --reward: unknown reward 'win' (known: gor, dpr, mar, pose)" drive --reward win
# parkrl alone lists its subcommands (and exits 2: nothing to do).
usage=$("$parkrl" 2>&1)
code=$?
if [[ $code -ne 2 ]] || ! printf '%s\n' "$usage" | grep -q '^  plan ' || ! printf '%s\n' "$usage" | grep -q '^  drive '; then
  echo "FAIL no arguments: exit $code, '$usage'"; fail=1
fi
before=$(stat -c %Y "$tmp/d/episode_000.json")
err=$("$parkrl" drive --scenario scenarios/rarlap.yaml --episodes 1 --out "$tmp/d" 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/d: already exists; choose another --out or pass --overwrite"
if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL exists: exit $code, got '$err' want '$want'"; fail=1; fi
if [[ $(stat -c %Y "$tmp/d/episode_000.json") != "$before" || ! -e "$tmp/d/episode_001.json" ]]; then
  echo "FAIL exists: the saved folder was touched"; fail=1
fi
# --tracker sets the planner's tracker: faster cruising and braking park the
# same two bay_easy episodes in fewer decisions, and planner.json says so.
steps_of() { sed -n 's/.* successes ([0-9]* %), \([0-9.]*\) steps per episode$/\1/p'; }
slow=$("$parkrl" drive --controller planner --scenario scenarios/bay_easy.yaml --episodes 2 | steps_of)
fast_out=$("$parkrl" drive --controller planner --scenario scenarios/bay_easy.yaml --episodes 2 \
  --tracker cruise_forward_m_s=2.5,decel_m_s2=2.0,final_approach_m_s=1.0 --out "$tmp/fast")
fast=$(steps_of <<<"$fast_out")
if ! grep -q '2/2 successes' <<<"$fast_out" || ! awk -v f="$fast" -v s="$slow" 'BEGIN { exit !(f > 0 && f < s) }' ||
   ! grep -q '"tracker":"cruise_forward_m_s=2.5,decel_m_s2=2.0,final_approach_m_s=1.0"' "$tmp/fast/planner.json"; then
  echo "FAIL tracker: $slow steps by default, $fast with it: $fast_out"; fail=1
fi
expect_error tracker_scripted "parkrl: error: --tracker: only --controller planner drives the path tracker it sets" \
  drive --tracker decel_m_s2=1
expect_error tracker_bound "parkrl: error: --tracker: decel_m_s2 must be a number in [0.1, 2.5], found '9'" \
  drive --controller planner --tracker decel_m_s2=9
# The rays' action mask over the planner: its 0.1 m margin blocks the planner's
# own route into a parallel slot now and then (the planner keeps 0.05 m
# there); with 0.03 m near the slot the route gets through.
masked=$("$parkrl" drive --controller planner --scenario scenarios/parallel_complex.yaml --sensor lidar120_low \
  --episodes 4 --seed 2000 --max-steps 600 --mask-redirect --mask-slot-margin 0.03 | tail -2 | head -1)
if ! grep -q '4/4 successes' <<<"$masked"; then echo "FAIL masked planner: $masked"; fail=1; fi
# Moving traffic: the planner's episodes on a traffic tier say how many of its
# collisions were with moving vehicles, and its metrics have their row.
traffic=$("$parkrl" drive --controller planner --scenario scenarios/bay_traffic.yaml --episodes 3 --out "$tmp/traffic")
if ! grep -q '^drive: [0-9]* collisions, [0-9]* of them with moving traffic$' <<<"$traffic" ||
   ! grep -q '| collision with moving traffic |' "$tmp/traffic/metrics.md"; then
  echo "FAIL traffic: $traffic"; fail=1
fi
expect_error traffic_yield_scripted "parkrl: error: --no-traffic-yield: only --controller planner waits for moving traffic" \
  drive --no-traffic-yield
# --traffic sets the planner's parts against moving traffic, and planner.json says which.
"$parkrl" drive --controller planner --scenario scenarios/bay_traffic.yaml --episodes 1 --traffic escape=0 \
  --out "$tmp/no_escape" >/dev/null
if ! grep -q '"traffic":"escape=0"' "$tmp/no_escape/planner.json"; then echo "FAIL traffic flag: $(cat "$tmp/no_escape/planner.json")"; fail=1; fi
expect_error traffic_scripted "parkrl: error: --traffic: only --controller planner has the settings it sets" \
  drive --traffic escape=0
expect_error traffic_switch "parkrl: error: --traffic: escape must be a whole number in [0, 1], found '2'" \
  drive --controller planner --traffic escape=2
expect_error mask_margin_alone "parkrl: error: --mask-slot-margin: sets a margin of the action mask; add --action-mask or --mask-redirect" \
  drive --mask-slot-margin 0.03
expect_error mask_margin_bound "parkrl: error: --mask-margin: must be in [0, 1] m, found 2" drive --action-mask --mask-margin 2
expect_error sensor "parkrl: error: --sensor: key 'sensor': unknown preset 'sonar' (known: rarlap, lidar64, lidar120, lidar120_low)" \
  drive --sensor sonar
# The tiers table from drive outputs laid out as tools/benchmark_tiers.sh lays them.
for c in scripted planner; do
  "$parkrl" drive --controller "$c" --scenario scenarios/bay_easy.yaml --episodes 2 --out "$tmp/tiers/bay_easy/$c" >/dev/null
done
table=$("$parkrl" tiers --dir "$tmp/tiers" --episodes 2 --seed 1 bay_easy 2>&1)
code=$?
if [[ $code -ne 0 ]] || ! grep -q '^| bay_easy | planner | 100 (100-100) | 0 (0-0) | 0 (0-0) |.* ms planning |$' <<<"$table" ||
   ! grep -q '^| bay_easy | scripted | 100 (100-100) |' "$tmp/tiers/table.md"; then
  echo "FAIL tiers: exit $code, '$table'"; fail=1
fi
err=$("$parkrl" tiers --dir "$tmp/none" bay_easy 2>&1 >/dev/null)
code=$?
if [[ $code -ne 2 || "$err" != "parkrl: error: --dir: $tmp/none: not a folder" ]]; then
  echo "FAIL tiers without a folder: exit $code, '$err'"; fail=1
fi
exit $fail
