#!/usr/bin/env bash
# The planner-free parker's training chain (tools/train_planner_free.sh),
# two of its stages (--from, --to) at a few thousand steps each: every stage
# starts from the one before it in the chain's folder, the first from the
# shipped checkpoint before it; the same flags give the same network bytes;
# --stage-steps trains one stage for its own number of steps; the summary
# holds a row per stage and per tier; bad flags end with one line
# and exit 2. `train --init-from` is refused where the run file's init_from is.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cd "$src"
export PARKRL=$parkrl
chain() { "$src/tools/train_planner_free.sh" "$@" 2>"$tmp/chain.err"; }
if ! chain --out "$tmp/a" --from planner_free_masked_explore_longer --to planner_free_masked_explore_more --steps 4096 \
  --stage-steps planner_free_masked_explore_more=8192 --episodes 2 >"$tmp/a.out"; then
  echo "FAIL chain: $(tail -3 "$tmp/chain.err")"; fail=1
fi
want="init_from: $src/models/planner_free_masked_explore"
if ! grep -qxF "$want" "$tmp/a/planner_free_masked_explore_longer/config.yaml"; then echo "FAIL first stage: no '$want'"; fail=1; fi
want="init_from: $tmp/a/planner_free_masked_explore_longer"
if ! grep -qxF "$want" "$tmp/a/planner_free_masked_explore_more/config.yaml"; then echo "FAIL second stage: no '$want'"; fail=1; fi
rows=$(grep -cE '^\| planner_free_masked_explore_(longer \| .* \| 4096|more \| .* \| 8192) \| [0-9.]+ \| [0-9.]+ \|$' "$tmp/a/summary.md")
if [[ $rows != 2 ]]; then echo "FAIL summary: $rows stage rows: $(cat "$tmp/a/summary.md")"; fail=1; fi
rows=$(grep -cE '^\| (bay(_easy|_normal|_complex)?|angled|parallel_normal) \| [0-9]+ \| [0-9]+ \| [0-9]+ \| [0-9]+ \|$' "$tmp/a/summary.md")
if [[ $rows != 6 ]]; then echo "FAIL summary: $rows tier rows: $(cat "$tmp/a/summary.md")"; fail=1; fi
chain --out "$tmp/b" --from planner_free_masked_explore_longer --to planner_free_masked_explore_more --steps 4096 \
  --stage-steps planner_free_masked_explore_more=8192 --episodes 0 >/dev/null
if ! cmp -s "$tmp/a/planner_free_masked_explore_more/checkpoint/model.safetensors" \
  "$tmp/b/planner_free_masked_explore_more/checkpoint/model.safetensors"; then
  echo "FAIL determinism: two chains with the same flags wrote different networks"; fail=1
fi
chain_error() {
  local want=$1 err code
  shift
  chain "$@" >/dev/null
  code=$?
  err=$(cat "$tmp/chain.err")
  if [[ $code -ne 2 || "$err" != "train_planner_free: $want" ]]; then echo "FAIL chain $*: exit $code, '$err'"; fail=1; fi
}
want_stages="planner_free planner_free_longer planner_free_masked planner_free_masked_longer planner_free_masked_explore planner_free_masked_explore_longer planner_free_masked_explore_more planner_free_masked_explore_wide planner_free_masked_explore_wider planner_free_masked_angled_path_wide planner_free_masked_open planner_free_masked_open_longer planner_free_masked_parallel_slot planner_free_masked_parallel_narrow planner_free_masked_parallel_narrow_longer planner_free_masked_parallel_more planner_free_masked_edge planner_free_masked_edge_spread planner_free_masked_edge_half"
chain_error "unknown stage 'planner_free_nope' (stages: ${want_stages})" \
  --out "$tmp/c" --from planner_free_nope
chain_error "unknown stage 'planner_free_nope' (stages: ${want_stages})" --out "$tmp/c" --stage-steps planner_free_nope=4096
chain_error "--stage-steps: expected STAGE=N (N a positive whole number), found 'planner_free=0'" --out "$tmp/c" \
  --stage-steps planner_free=0
chain_error "--from planner_free_masked comes after --to planner_free_longer" --out "$tmp/c" --from planner_free_masked --to planner_free_longer
chain_error "--steps: not a positive whole number: '0'" --out "$tmp/c" --steps 0
chain_error "$tmp/a exists (--overwrite replaces it)" --out "$tmp/a"
chain_error "--episodes must be a whole number in [0, 10000], found '20000'" --out "$tmp/c" --episodes 20000
# A stage that parkrl refuses ends the chain with parkrl's line and status.
chain --out "$tmp/d" --from planner_free_masked_explore_wider --steps 99999999999999 >/dev/null
code=$?
last=$(tail -1 "$tmp/chain.err")
want="train_planner_free: parkrl: error: --steps must be in [1, 1000000000000], found 99999999999999 (log: $tmp/d/planner_free_masked_explore_wider.log)"
if [[ $code -ne 2 || "$last" != "$want" ]]; then echo "FAIL chain stage refused: exit $code, '$last'"; fail=1; fi
if [[ -e $tmp/c ]]; then echo "FAIL chain errors: output left"; fail=1; fi
expect_error init_from_resume "parkrl: error: --reward, --algo, --seed, --envs and --init-from cannot change on --resume" \
  train --resume --init-from models/planner_free
expect_error init_from_imitation \
  "parkrl: error: scenarios/runs/planner_free_ppo.yaml:49: key 'init_from': starts from a trained checkpoint: it excludes imitation (imitation.demo_episodes)" \
  train --config scenarios/runs/planner_free_ppo.yaml --init-from models/planner_free
exit $fail
