#!/usr/bin/env bash
# The planner-free parker's tools end to end: a run file with the slot
# observation and the replan teacher trains; `bench decide` times its
# decisions beside the planner and refuses a policy that sees the route;
# `drive --controller replan` drives the teacher; a gear-head run trains
# with the standstill teacher and its checkpoint loads for evaluation.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cd "$src"
cat > "$tmp/run.yaml" <<YAML
name: tiny_planner_free
algo: ppo
scenario: $src/scenarios/bay_easy.yaml
env: {control: full, observation: slot, sensor: lidar120, reward: pose, max_steps: 400}
imitation: {teacher: replan, replan_every: 5, lanes: 2, demo_episodes: 2, epochs: 2}
ppo: {buffer_size: 256, minibatch_size: 64, epochs: 1, hidden_units: 16}
envs: 4
threads: 2
total_steps: 256
log_every_steps: 256
YAML
if ! "$parkrl" train --config "$tmp/run.yaml" --out "$tmp/run" > "$tmp/log" 2>&1; then
  echo "FAIL train: $(tail -3 "$tmp/log")"; fail=1
fi
if ! grep -Eq "imitation: cloning +2 episodes" "$tmp/log"; then echo "FAIL train: no cloning line: $(cat "$tmp/log")"; fail=1; fi
sed -e 's/teacher: replan, replan_every: 5/teacher: standstill/' -e 's/hidden_units: 16}/hidden_units: 16, actor_head: gear}/' \
  "$tmp/run.yaml" > "$tmp/gear.yaml"
if ! "$parkrl" train --config "$tmp/gear.yaml" --out "$tmp/gear" > "$tmp/gear.log" 2>&1; then
  echo "FAIL train gear: $(tail -3 "$tmp/gear.log")"; fail=1
fi
if ! grep -Eq "imitation: cloning .* gear cross-entropy [0-9.]+, accuracy [0-9.]+$" "$tmp/gear.log"; then
  echo "FAIL train gear: no gear line: $(cat "$tmp/gear.log")"; fail=1
fi
out=$("$parkrl" eval --checkpoint "$tmp/gear" --scenario scenarios/bay_easy.yaml --episodes 1 --deterministic 2>&1)
if [[ $? -ne 0 ]]; then echo "FAIL eval gear: $out"; fail=1; fi
# --mask sets the action mask's settings for one evaluation and turns it on; a bad value ends before any work.
# The metrics say what the evaluation changed.
out=$("$parkrl" eval --checkpoint "$tmp/gear" --scenario scenarios/bay_easy.yaml --episodes 1 --deterministic \
  --mask slot_speed_margin_s=0.04,redirect=1 --out "$tmp/eval_mask" 2>&1)
if [[ $? -ne 0 ]] || ! grep -q 'action mask with redirects' <<<"$out"; then echo "FAIL eval --mask: $out"; fail=1; fi
if ! grep -q '"settings": "--mask slot_speed_margin_s=0.04,redirect=1"' "$tmp/eval_mask/metrics.json" ||
   ! grep -q 'Evaluated with `--mask slot_speed_margin_s=0.04,redirect=1`.' "$tmp/eval_mask/metrics.md"; then
  echo "FAIL eval --mask: the metrics do not say it: $(head -c 400 "$tmp/eval_mask/metrics.json")"; fail=1
fi
expect_error eval_mask "parkrl: error: --mask: slot_speed_margin_s must be a number in [0, 2], found '9'" \
  eval --checkpoint "$tmp/gear" --scenario scenarios/bay_easy.yaml --mask slot_speed_margin_s=9
# --escape sets the stall escape's settings and turns it on; the eval says how often it ran and the
# metrics record it; a bad value ends before any work.
out=$("$parkrl" eval --checkpoint "$tmp/gear" --scenario scenarios/bay_easy.yaml --episodes 1 --deterministic \
  --escape window_steps=5,escape_steps=3 --out "$tmp/eval_escape" 2>&1)
if [[ $? -ne 0 ]] || ! grep -Eq '^eval: the stall escape ran [0-9]+ times in [01] of 1 episodes, [01] of which parked$' <<<"$out"; then
  echo "FAIL eval --escape: $out"; fail=1
fi
if ! grep -q '"settings": "--escape window_steps=5,escape_steps=3"' "$tmp/eval_escape/metrics.json" ||
   ! grep -q '"format":"parkrl.stall_escape.v1","episodes":1,' "$tmp/eval_escape/stall_escape.json"; then
  echo "FAIL eval --escape: the metrics do not say it: $(head -c 400 "$tmp/eval_escape/metrics.json")"; fail=1
fi
expect_error eval_escape "parkrl: error: --escape: window_steps must be a whole number in [1, 10000], found '2.5'" \
  eval --checkpoint "$tmp/gear" --scenario scenarios/bay_easy.yaml --escape window_steps=2.5
out=$("$parkrl" bench decide --checkpoint "$tmp/run" --scenario scenarios/bay_easy.yaml --episodes 1 \
  --mask lot_bounds=1,speed_margin_s=0.03 2>&1)
code=$?
row=$(printf '%s\n' "$out" | grep '^bay_easy ')
if [[ $code -ne 0 || -z "$row" ]]; then echo "FAIL decide: exit $code, '$out'"; fail=1; fi
# decisions, median and p99 (us), planned share, planner median and p95 (ms), ratio
if ! printf '%s\n' "$row" | grep -Eq '^bay_easy +[1-9][0-9]* +[0-9.]+ +[0-9.]+ +100% +[0-9.]+ +[0-9.]+ +[0-9]+x$'; then
  echo "FAIL decide: row '$row'"; fail=1
fi
err=$("$parkrl" bench env --mask lot_bounds=1 2>&1 >/dev/null)
if [[ $? -ne 2 || "$err" != "parkrl: error: bench: --mask: only decide drives the action mask" ]]; then
  echo "FAIL bench --mask: '$err'"; fail=1
fi
err=$("$parkrl" bench decide --checkpoint models/guided_parker --episodes 1 2>&1 >/dev/null)
code=$?
want="parkrl: error: bench decide: the checkpoint in models/guided_parker sees the planner's route (observation 'guided'); its decisions include planning"
if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL decide guided: exit $code, got '$err'"; fail=1; fi
err=$("$parkrl" bench decide 2>&1 >/dev/null)
if [[ $? -ne 2 || "$err" != "parkrl: error: bench decide: --checkpoint RUN is required" ]]; then echo "FAIL decide alone: '$err'"; fail=1; fi
out=$("$parkrl" drive --controller replan --replan-every 10 --scenario scenarios/bay_easy.yaml --episodes 1)
if [[ $? -ne 0 ]] || ! printf '%s\n' "$out" | grep -q 'replans: [1-9][0-9]* searches, 0 found nothing'; then
  echo "FAIL drive replan: $out"; fail=1
fi
err=$("$parkrl" drive --controller replan --replan-every 0 2>&1 >/dev/null)
if [[ $? -ne 2 || "$err" != "parkrl: error: --replan-every must be in [1, 100], found 0" ]]; then
  echo "FAIL drive replan-every: '$err'"; fail=1
fi
# Benchmark flags beyond their bounds: one line, exit 2, before any work.
bench_error() {
  local want=$1 err code
  shift
  err=$("$parkrl" bench "$@" 2>&1 >/dev/null)
  code=$?
  if [[ $code -ne 2 || "$err" != "parkrl: error: $want" ]]; then echo "FAIL bench $*: exit $code, '$err'"; fail=1; fi
}
bench_error "--seconds must be in (0, 3600], found 0.000000" env --seconds 0
bench_error "--parked-cars must be in [0, 20000], found -3" sim --parked-cars -3
bench_error "--envs must be in [1, 4096], found 100000000" env --envs 100000000
bench_error "bench clone: --demos must be in [1, 100000], --epochs in [1, 1000], --dagger in [0, 100], --dagger-episodes in [1, 100000]" \
  clone --demos 0
exit $fail
