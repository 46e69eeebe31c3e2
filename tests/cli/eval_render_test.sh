#!/usr/bin/env bash
# parkrl eval, render and compare end to end on a tiny trained run: the files
# they promise, the same bytes for the same seed, and bad input (a missing
# checkpoint, a scenario whose observations do not fit the checkpoint, an
# empty episode file, an empty metrics file or training log, an existing
# output folder) -> exit status 2 with one line, nothing written.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; fi; }
# expect_error CMD... : exit 2 and exactly one line on stderr, printed back.
expect_error() {
  local err code
  err=$("$@" 2>&1 >/dev/null)
  code=$?
  if [[ $code -ne 2 || $(printf '%s\n' "$err" | wc -l) -ne 1 ]]; then
    echo "FAIL: '$*' gave exit $code and '$err'"; fail=1
  fi
  printf '%s' "$err"
}

cat > "$tmp/run.yaml" <<YAML
name: tiny
algo: ppo
scenario: $src/scenarios/rarlap.yaml
env: {control: rarlap, observation: rarlap, reward: mar, max_steps: 40}
ppo: {buffer_size: 256, minibatch_size: 64, epochs: 1, hidden_units: 16}
envs: 4
threads: 2
total_steps: 2048
checkpoint_every_steps: 1000000000
log_every_steps: 512
YAML
"$parkrl" train --config "$tmp/run.yaml" --out "$tmp/run" > /dev/null 2>&1 || { echo "FAIL: train"; exit 1; }

# eval: metrics.json (success_rate in [0, 1]), metrics.md, every episode.
"$parkrl" eval --checkpoint "$tmp/run" --scenario "$src/scenarios/rarlap_noisy.yaml" --episodes 6 --seed 5 --out "$tmp/eval" --images 2 > /dev/null
check '[[ -s $tmp/eval/metrics.md && -s $tmp/eval/episodes/episode_005.json && -s $tmp/eval/episodes/scenario_005.json && -s $tmp/eval/episode_001.png ]]' "eval files"
check 'grep -q "| success |" "$tmp/eval/metrics.md"' "metrics.md table"
rate=$(grep -o '"success_rate": [0-9.e-]*' "$tmp/eval/metrics.json" | head -1 | grep -o '[0-9.e-]*$')
check 'awk -v r="$rate" "BEGIN { exit !(r >= 0 && r <= 1) }"' "success_rate '$rate' in [0, 1]"
# Same seed, same bytes (sampled actions included).
"$parkrl" eval --checkpoint "$tmp/run" --scenario "$src/scenarios/rarlap_noisy.yaml" --episodes 6 --seed 5 --out "$tmp/eval_again" --images 0 > /dev/null
check 'cmp -s "$tmp/eval/metrics.json" "$tmp/eval_again/metrics.json"' "eval is not deterministic"
"$parkrl" eval --checkpoint "$tmp/run" --scenario "$src/scenarios/rarlap_noisy.yaml" --episodes 6 --seed 6 --deterministic --out "$tmp/eval_b" --images 0 > /dev/null

# render: from the folder, from the checkpoint, learning curves.
"$parkrl" render --from "$tmp/eval" --episodes 3 --overlay --videos 1 --out "$tmp/render" > /dev/null
check '[[ -s $tmp/render/episode_002.png && -s $tmp/render/montage.png && -s $tmp/render/overlay.png && -s $tmp/render/episode_000.mp4 ]]' "render --from files"
"$parkrl" render --checkpoint "$tmp/run" --scenario "$src/scenarios/rarlap.yaml" --episodes 2 --colour gear --out "$tmp/render_ck" > /dev/null
check '[[ -s $tmp/render_ck/episode_001.png && -s $tmp/render_ck/montage.png ]]' "render --checkpoint files"
"$parkrl" render --curves "tiny=$tmp/run/progress.csv" "$tmp/run/progress.csv" --out "$tmp/curves" > /dev/null
check '[[ -s $tmp/curves/learning_curves.png ]]' "learning curves"

# compare: two groups, the table and the test line; training logs among themselves.
out=$("$parkrl" compare "a=$tmp/eval/metrics.json" "b=$tmp/eval_b/metrics.json" --out "$tmp/compare.md")
check 'grep -q "| a vs b |" "$tmp/compare.md"' "compare table: $out"
out=$("$parkrl" compare "c=$tmp/run/progress.csv" "d=$tmp/run/progress.csv")
check 'grep -q "| c vs d |" <<<"$out"' "compare training logs: $out"
err=$(expect_error "$parkrl" compare "a=$tmp/eval/metrics.json" "c=$tmp/run/progress.csv")
check '[[ "$err" == "parkrl: error: $tmp/run/progress.csv: a training log compared with metrics files ($tmp/eval/metrics.json); compare one kind: metrics.json files or progress.csv files" ]]' "compare of two kinds: '$err'"

# Bad input.
err=$(expect_error "$parkrl" eval --checkpoint "$tmp/nothing" --scenario "$src/scenarios/rarlap.yaml")
check '[[ "$err" == *"$tmp/nothing"* ]]' "missing checkpoint names the folder: '$err'"
sed -e "s|../sumo_net/rarlap|$src/sumo_net/rarlap|" -e 's/^sensor: rarlap/sensor: lidar64/' "$src/scenarios/rarlap.yaml" > "$tmp/lidar.yaml"
err=$(expect_error "$parkrl" eval --checkpoint "$tmp/run" --scenario "$tmp/lidar.yaml" --out "$tmp/eval_lidar")
check '[[ "$err" == *"gives 71 observations"*"expects 17"* && ! -e $tmp/eval_lidar ]]' "observation mismatch: '$err'"
mkdir -p "$tmp/empty_eps/episodes"
: > "$tmp/empty_eps/episodes/episode_000.json"
cp "$tmp/eval/episodes/scenario_000.json" "$tmp/empty_eps/episodes/"
err=$(expect_error "$parkrl" eval --checkpoint "$tmp/run" --scenario "$src/scenarios/rarlap.yaml" --shot-assist --out "$tmp/eval_shot")
check '[[ "$err" == "parkrl: error: --shot-assist drives the full control mode; the checkpoint in $tmp/run was trained in rarlap mode" ]]' "shot assist in rarlap mode: $err"
check '[[ ! -e "$tmp/eval_shot" ]]' "shot assist error left a folder"
err=$(expect_error "$parkrl" render --from "$tmp/empty_eps" --out "$tmp/render_empty")
check '[[ "$err" == *"episode_000.json: empty file" && ! -e $tmp/render_empty ]]' "empty episode file: '$err'"
: > "$tmp/empty_metrics.json"
err=$(expect_error "$parkrl" compare "$tmp/empty_metrics.json" "$tmp/eval/metrics.json")
check '[[ "$err" == *"empty_metrics.json: empty file" ]]' "empty metrics: '$err'"
: > "$tmp/empty.csv"
err=$(expect_error "$parkrl" render --curves "$tmp/empty.csv" --out "$tmp/curves_empty")
check '[[ "$err" == *"empty.csv"* && ! -e $tmp/curves_empty ]]' "empty training log: '$err'"
before=$(cat "$tmp/render/montage.png" | md5sum)
err=$(expect_error "$parkrl" render --from "$tmp/eval" --out "$tmp/render")
check '[[ $(cat "$tmp/render/montage.png" | md5sum) == "$before" ]]' "an existing --out was touched"
exit $fail
