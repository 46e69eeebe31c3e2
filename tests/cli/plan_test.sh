#!/usr/bin/env bash
# parkrl plan and drive --controller planner: a path.json with poses and
# gears and a PNG; the planner parks with the ODE car and writes metrics;
# a spec that requires a path reports the scenarios it rejected; bad input
# fails with one line, exit status 2, and no folder.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cd "$src"
out=$("$parkrl" plan --scenario scenarios/bay_normal.yaml --seed 3 --out "$tmp/p")
if [[ $? -ne 0 ]] || ! printf '%s\n' "$out" | grep -q '1/1 paths found'; then echo "FAIL plan: $out"; fail=1; fi
for f in path.json path.png path_scenario.json; do
  if [[ ! -s "$tmp/p/$f" ]]; then echo "FAIL plan: $f missing"; fail=1; fi
done
if ! python3 - "$tmp/p/path.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
assert p["format"] == "parkrl.path.v1" and p["found"], p.get("why_not")
assert len(p["poses"]) > 10 and all(q["gear"] in (1, -1) for q in p["poses"])
assert p["length_m"] > 1 and p["expansions"] > 0 and p["planning_time_s"] > 0
assert sum(a["gear"] != b["gear"] for a, b in zip(p["poses"], p["poses"][1:])) == p["cusps"]
PY
then echo "FAIL plan: path.json content"; fail=1; fi
out=$("$parkrl" drive --controller planner --scenario scenarios/bay_normal.yaml --episodes 2 --seed 1000 --out "$tmp/d")
if [[ $? -ne 0 ]] || ! printf '%s\n' "$out" | grep -q '2/2 successes'; then echo "FAIL drive planner: $out"; fail=1; fi
for f in metrics.json metrics.md planner.json episode_000.png; do
  if [[ ! -s "$tmp/d/$f" ]]; then echo "FAIL drive planner: $f missing"; fail=1; fi
done
# A spec that requires a path: generate says how many it rejected.
sed 's/^direction: forward/direction: forward\nfeasibility: {require_path: true, max_expansions: 20000}/' scenarios/bay.yaml >"$tmp/feasible.yaml"
sed -i 's|{dir: ../sumo_net/bay}|{dir: '"$src"'/sumo_net/bay}|' "$tmp/feasible.yaml"
out=$("$parkrl" generate --scenario "$tmp/feasible.yaml" --count 3 --seed 1 --out "$tmp/g")
if [[ $? -ne 0 ]] || ! printf '%s\n' "$out" | grep -q 'the planner rejected [0-9]* of [0-9]* drawn scenarios as unsolvable'; then
  echo "FAIL generate feasibility: $out"; fail=1
fi
expect_error mode "parkrl: error: --controller planner drives the full mode (steering and signed speed), not --mode rarlap" \
  drive --controller planner --mode rarlap
expect_error count "parkrl: error: --count must be in [1, 100000], found 0" plan --count 0
expect_error count_huge "parkrl: error: --count must be in [1, 100000], found 2000000000" plan --count 2000000000
expect_error resolution "parkrl: error: --xy-resolution must be in [0.05, 5], found 0.000000" plan --xy-resolution 0
# Counts that multiply the search's work are bounded above, as are the others.
expect_error steer_samples "parkrl: error: --steer-samples must be in [1, 101], found 100000000.000000" \
  plan --steer-samples 100000000
expect_error expansions "parkrl: error: --max-expansions must be in [1, 10000000], found 2000000000.000000" \
  plan --max-expansions 2000000000
expect_error max_time "parkrl: error: --max-time must be in (0, 3600], found nan" plan --max-time nan
sed 's/^direction: forward/direction: forward\nfeasibility: {margin_m: 2}/' scenarios/bay.yaml >"$tmp/bad.yaml"
line=$(grep -n '^feasibility' "$tmp/bad.yaml" | cut -d: -f1)
expect_error margin "parkrl: error: $tmp/bad.yaml:$line: key 'feasibility.margin_m': must be in [0, 0.5]" plan --scenario "$tmp/bad.yaml"
exit $fail
