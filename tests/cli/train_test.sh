#!/usr/bin/env bash
# parkrl train end to end: SIGINT writes a checkpoint and exits 0; --resume
# finishes the run; a truncated checkpoint is refused (exit 2, one line);
# a learning rate that would diverge is refused when the run file is read;
# eval reads the checkpoint.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cat > "$tmp/run.yaml" <<YAML
name: tiny
algo: ppo
scenario: $src/scenarios/rarlap.yaml
env: {control: rarlap, observation: rarlap, reward: mar, max_steps: 50}
ppo: {buffer_size: 256, minibatch_size: 64, epochs: 2, hidden_units: 16}
envs: 4
threads: 2
total_steps: 100000000
checkpoint_every_steps: 1000000000
log_every_steps: 1024
YAML
"$parkrl" train --config "$tmp/run.yaml" --out "$tmp/run" > "$tmp/log" 2>&1 &
pid=$!
sleep 4
kill -INT $pid
wait $pid
code=$?
if [[ $code -ne 0 ]]; then echo "FAIL sigint: exit $code"; cat "$tmp/log"; fail=1; fi
if ! grep -q "interrupted at step" "$tmp/log"; then echo "FAIL sigint: no 'interrupted' line"; fail=1; fi
if [[ ! -s "$tmp/run/checkpoint/model.safetensors" ]]; then echo "FAIL sigint: no checkpoint"; fail=1; fi
step=$(grep -o '"step": [0-9]*' "$tmp/run/checkpoint/state.json" | grep -o '[0-9]*$')
"$parkrl" train --resume --out "$tmp/run" --steps $((step + 512)) --threads 1 > "$tmp/log2" 2>&1
code=$?
if [[ $code -ne 0 ]] || ! grep -q "done at step" "$tmp/log2"; then echo "FAIL resume: exit $code"; cat "$tmp/log2"; fail=1; fi
# --help shows the defaults, so a user sees what a flag does when left out.
if ! "$parkrl" eval --help | grep -q -- '--episodes INT=100'; then echo "FAIL help: no default for eval --episodes"; fail=1; fi
# On --resume the thread count may change (speed only); the seed may not.
err=$("$parkrl" train --resume --out "$tmp/run" --seed 7 2>&1 >/dev/null)
code=$?
want="parkrl: error: --reward, --algo, --seed, --envs and --init-from cannot change on --resume"
if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL resume --seed: exit $code, got '$err'"; fail=1; fi
# One TensorBoard file however often the run resumes (TensorBoard would plot each file as a run of its own).
events=$(ls "$tmp/run" | grep -c '^events.out.tfevents')
if [[ $events -ne 1 ]]; then echo "FAIL resume: $events TensorBoard event files, want 1"; fail=1; fi

out=$("$parkrl" eval --checkpoint "$tmp/run" --scenario "$src/scenarios/rarlap.yaml" --episodes 2 --out "$tmp/eval")
if [[ $? -ne 0 ]] || ! grep -q '"success_rate"' "$tmp/eval/metrics.json"; then echo "FAIL eval: $out"; fail=1; fi

# A damaged progress.csv on --resume: one located line, exit 2, the log as it was.
cp -r "$tmp/run" "$tmp/badlog"
printf 'x12,3\n' >> "$tmp/badlog/progress.csv"
lines=$(wc -l < "$tmp/badlog/progress.csv")
err=$("$parkrl" train --resume --out "$tmp/badlog" --steps $((step + 1024)) 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/badlog/progress.csv:$lines: expected the step first in the row, found 'x12'"
if [[ $code -ne 2 || "$err" != "$want" || $(wc -l < "$tmp/badlog/progress.csv") -ne $lines ]]; then
  echo "FAIL damaged progress.csv: exit $code, got '$err' want '$want'"; fail=1
fi

cp -r "$tmp/run" "$tmp/broken"
truncate -s 100 "$tmp/broken/checkpoint/model.safetensors"
err=$("$parkrl" train --resume --out "$tmp/broken" 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/broken/checkpoint/model.safetensors: has 100 bytes, the checkpoint says"
if [[ $code -ne 2 || "$err" != "$want"* || $(printf '%s\n' "$err" | wc -l) -ne 1 ]]; then
  echo "FAIL truncated: exit $code, got '$err'"; fail=1
fi
err=$("$parkrl" eval --checkpoint "$tmp/broken" --scenario "$src/scenarios/rarlap.yaml" 2>&1 >/dev/null)
if [[ $? -ne 2 || "$err" != "$want"* ]]; then echo "FAIL eval truncated: got '$err'"; fail=1; fi

# Divergence (the guard itself is tested in tests/trainer/train_test.cpp):
# the learning rate that blew the weights up is now refused when read.
sed -e 's/hidden_units: 16}/hidden_units: 16, learning_rate: 1.0e30}/' "$tmp/run.yaml" > "$tmp/nan.yaml"
err=$("$parkrl" train --config "$tmp/nan.yaml" --out "$tmp/nan" 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/nan.yaml:5: key 'ppo.learning_rate': must be in [0, 1] (docs/input_limits.md), found 1e+30"
if [[ $code -ne 2 || "$err" != "$want" || -e "$tmp/nan" ]]; then echo "FAIL nan: exit $code, got '$err'"; fail=1; fi
err=$("$parkrl" train --config "$tmp/run.yaml" --reward win --out "$tmp/bad" 2>&1 >/dev/null)
if [[ $? -ne 2 || "$err" != "parkrl: error: --reward: unknown reward 'win' (known: gor, dpr, mar, pose)" || -e "$tmp/bad" ]]; then
  echo "FAIL bad reward: got '$err'"; fail=1
fi
# --reward lands in the saved configuration, so a resumed run keeps it.
"$parkrl" train --config "$tmp/run.yaml" --reward gor --steps 256 --out "$tmp/gor" > /dev/null 2>&1
if ! grep -q '^reward: gor' "$tmp/gor/config.yaml"; then echo "FAIL reward flag not saved"; fail=1; fi
exit $fail
