#!/usr/bin/env bash
# The shipped learned parker (models/guided_parker) loads with today's code
# (its observation layout is the env's) and parks from the aisle lane of an
# empty lot; on held-out scenarios of bay_normal and parallel_normal (a seed
# the tiers table does not use) it parks at least 18 of 20, where the same
# env with an untrained network (one PPO update from its initialisation, no
# imitation) parks fewer than 4: the network, not the route alone, parks.
# The planner-free parker (models/planner_free_longer) parks at least 17 of
# those 20 bay_normal scenarios (20 measured) without a planner, the masked
# one at least 18 of them and of 20 angled ones, at least 16 of 20
# bay_complex ones without a collision, and at least 17 of 20 parallel_normal
# ones, with the shot at least 18 of 20 of heldout_curb_kerbed, and with the map's slot edge at least 15 of
# 20 of heldout_curb. A checkpoint whose weights were cut short is a one-line error.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cd "$src"
out=$("$parkrl" eval --checkpoint models/guided_parker --scenario scenarios/bay_easy.yaml --episodes 3 --seed 1000 \
  --deterministic 2>&1)
code=$?
if [[ $code -ne 0 ]] || ! printf '%s\n' "$out" | grep -q 'success 100.00'; then
  echo "FAIL shipped model: exit $code: $out"; fail=1
fi
# success_of CHECKPOINT TIER [EVAL FLAGS...]: the eval's success in % (an integer), on 20 episodes of seed 77.
success_of() {
  "$parkrl" eval --checkpoint "$1" --scenario "scenarios/$2.yaml" --episodes 20 --seed 77 --deterministic "${@:3}" 2>&1 |
    sed -n 's/.*deterministic actions[^)]*): success \([0-9]*\)\..*/\1/p'
}
# expect_parks LABEL CHECKPOINT TIER MIN [EVAL FLAGS...]: its success_of at least MIN %.
expect_parks() {
  local got
  got=$(success_of "$2" "$3" "${@:5}")
  if [[ -z "$got" || "$got" -lt $4 ]]; then echo "FAIL $1 on $3 ${*:5}: ${got:-no result} % of 20"; fail=1; fi
}
for tier in bay_normal parallel_normal; do expect_parks "shipped model" models/guided_parker "$tier" 90; done
expect_parks "planner-free model" models/planner_free_longer bay_normal 85
# The masked planner-free parker (models/planner_free_masked_parallel_more: HOPE's action mask from the
# rays) parks at least 18 of those 20 (20 measured), at least 18 of 20 angled scenarios (20 measured), at least 16 of
# 20 bay_complex scenarios (19 measured) driving into nothing, and at least 17 of 20 parallel_normal ones (19 measured).
for tier in bay_normal angled; do expect_parks "masked planner-free model" models/planner_free_masked_parallel_more "$tier" 90; done
expect_parks "masked planner-free model" models/planner_free_masked_parallel_more parallel_normal 85
line=$("$parkrl" eval --checkpoint models/planner_free_masked_parallel_more --scenario scenarios/bay_complex.yaml --episodes 20 \
  --seed 77 --deterministic 2>&1)
got=$(sed -n 's/.*deterministic actions[^)]*): success \([0-9]*\)\..*/\1/p' <<<"$line")
collisions=$(sed -n 's/.*, collision \([0-9]*\)\..*/\1/p' <<<"$line")
if [[ -z "$got" || "$got" -lt 80 || "$collisions" != 0 ]]; then
  echo "FAIL masked planner-free model on bay_complex: ${got:-no result} % parked, ${collisions:-no result} % collisions"; fail=1
fi
# With HOPE's shot, on heldout_curb_kerbed (a curb behind the spaces) the masked parker parks at least 18 of
# 20 (20 measured): a shot that the mask's redirects rock in place gets no nearer its end and is given up
# (without that rule, 10 of 20 of seed 3000 timed out on their shot).
expect_parks "masked planner-free model" models/planner_free_masked_parallel_more heldout_curb_kerbed 90 --shot-assist
# On heldout_curb (no curb behind its spaces) it parks none of those 20 alone; with the target slot's back edge
# drawn from the map into its rays as a curb (--map-slot-edge) at least 15 (17 measured).
expect_parks "masked planner-free model" models/planner_free_masked_parallel_more heldout_curb 75 --map-slot-edge
# With the shot as well at least 19 of them (20 measured): the shot is checked against the drawn curb too, or
# the mask holds a shot that crosses it (18 then).
expect_parks "masked planner-free model" models/planner_free_masked_parallel_more heldout_curb 95 --map-slot-edge --shot-assist
# The shipped planner-free parker (models/planner_free_masked_edge_half: trained with the map's slot edge in
# its rays, env.map_slot_edge) parks at least 18 of 20 bay_normal (20 measured), angled (19), bay_complex (19)
# and parallel_complex (20) scenarios of seed 77, at least 17 of parallel_normal (19), and at least 18 of
# heldout_curb (20), a SUMO street no run trains on, with no flag: the edge is in its run file.
for tier in bay_normal angled bay_complex parallel_complex heldout_curb; do
  expect_parks "shipped planner-free model" models/planner_free_masked_edge_half "$tier" 90
done
expect_parks "shipped planner-free model" models/planner_free_masked_edge_half parallel_normal 85
# The shipped run's network and env, untrained: its config without the imitation block, one PPO update.
sed -e '/^imitation:/,/^[a-z]/{/^imitation:/d;/^ /d}' -e 's|^curriculum: .*|scenario: '"$src"'/scenarios/bay_normal.yaml|' \
  -e 's/^envs: .*/envs: 2/' -e 's/^total_steps: .*/total_steps: 1/' -e 's/^checkpoint_every_steps: .*/checkpoint_every_steps: 1/' \
  -e 's/^log_every_steps: .*/log_every_steps: 1/' models/guided_parker/config.yaml >"$tmp/untrained.yaml"
if ! "$parkrl" train --config "$tmp/untrained.yaml" --out "$tmp/untrained" >/dev/null 2>&1; then
  echo "FAIL untrained run: $(cat "$tmp/untrained.yaml")"; fail=1
else
  got=$(success_of "$tmp/untrained" bay_normal)
  if [[ -z "$got" || "$got" -ge 20 ]]; then echo "FAIL untrained network on bay_normal: ${got:-no result} % of 20"; fail=1; fi
fi
cp -r models/guided_parker "$tmp/cut"
truncate -s 1000 "$tmp/cut/checkpoint/model.safetensors"
err=$("$parkrl" eval --checkpoint "$tmp/cut" --scenario scenarios/bay_easy.yaml --episodes 1 2>&1 >/dev/null)
code=$?
if [[ $code -ne 2 || $(printf '%s\n' "$err" | wc -l) -ne 1 || "$err" != *model.safetensors* ]]; then
  echo "FAIL truncated: exit $code, '$err'"; fail=1
fi
exit $fail
