#!/usr/bin/env bash
# Which of ML-Agents' implementation choices decide the paper's PPO row?
# Trains PPO-MAR on the paper's scene with the faithful preset
# (trainer/configs/rarlap_ppo.yaml) and with one choice at a time put back to
# parkrl's own PPO (leave-one-out), N seeds each; evaluates every run on 200
# episodes with sampled actions (as reproduce_rarlap.sh) and writes
# OUT/ablation.md (docs/rarlap/mlagents_fidelity.md explains the choices).
#
#   tools/ablate_mlagents.sh [--seeds N] [--first-seed F] [--steps N] [--episodes N] [--variants "a b"] [--threads N] [--out DIR]
#
# Seeds F .. F+N-1 (F = 1 unless given): two invocations with different
# --first-seed split one variant's seeds between them; the table is written
# over the seeds of the invocation.
# --threads 1 lets two invocations with different --variants share 2 cores
# (the bytes do not depend on the thread count).
#
# Variants: faithful, parkrl (every choice put back), one choice put back
# each, rollout_normalizer (one more ML-Agents choice added), and two of
# parkrl's own choices added to the faithful preset (scaled_rewards,
# no_value_clip), and two combinations that keep the no_value_clip change
# with epsilon decaying to 0 (unclipped_orthogonal, unclipped_no_clip_end:
# what earlier runs measured by a bug, docs/rarlap/mlagents_fidelity.md),
# and unclipped_action_clip (no_value_clip with no_action_clip). A run
# folder that is complete is kept, so the script can be stopped and started
# again.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

seeds=3
first_seed=1
steps=2000000
episodes=200
out="$root/runs/ablation"
variants=""
threads=2
while (($#)); do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --first-seed) first_seed=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --episodes) episodes=$2; shift 2 ;;
    --variants) variants=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n 2,25p "$0"; exit 0 ;;
    *) echo "ablate_mlagents: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

# name -> "the ppo keys it sets | what that changes" (parkrl's own values are
# those of trainer/configs/full_ppo.yaml and ppo.h).
declare -A variant=(
  [faithful]="|every ML-Agents choice (the rarlap preset)"
  [parkrl]="init: cleanrl, activation: tanh, action_clip: 1, advantage_normalization: minibatch, entropy_over_actions: sum, value_coef: 0.5, observation_clip: 10, clip_end: 0|none: parkrl's own PPO with the paper's hyperparameters (the previous preset)"
  [no_action_clip]="action_clip: 1|the action is clamp(a, -1, 1), not clamp(a, -3, 3) / 3"
  [no_swish]="activation: tanh|tanh hidden layers, not Swish"
  [no_init]="init: cleanrl|orthogonal init (gains sqrt 2, 0.01, 1), not Kaiming / 0.2 / Xavier"
  [no_buffer_advantages]="advantage_normalization: minibatch|advantages normalised per minibatch, not over the buffer"
  [no_value_weight]="value_coef: 0.5|value loss weight 0.25 x squared error, not 0.5"
  [no_observation_clip]="observation_clip: 10|observations clipped at 10 std, not 5"
  [no_clip_end]="clip_end: 0|epsilon decays to 0, not 0.1"
  [rollout_normalizer]="normalizer_update: rollout|(added) ML-Agents' normaliser timing: it learns once per rollout, the values are re-estimated"
  [scaled_rewards]="scale_rewards: true|(parkrl's, added) rewards divided by the std of the discounted return"
  [no_value_clip]="clip_value: false|(parkrl's, added) the value loss is not clipped around the old values"
  [unclipped_orthogonal]="clip_value: false, init: cleanrl, clip_end: 0|no_value_clip, no_init and no_clip_end together"
  [unclipped_no_clip_end]="clip_value: false, clip_end: 0|no_value_clip and no_clip_end together"
  [unclipped_action_clip]="clip_value: false, action_clip: 1|no_value_clip and no_action_clip together (the two that collapse no seed of 5)"
)
keys() { echo "${variant[$1]%%|*}"; }
what() { echo "${variant[$1]#*|}"; }
order="faithful parkrl no_action_clip no_swish no_init no_buffer_advantages no_value_weight no_observation_clip no_clip_end rollout_normalizer scaled_rewards no_value_clip unclipped_orthogonal unclipped_no_clip_end unclipped_action_clip"
[[ -z $variants ]] && variants=$order
for v in $variants; do
  [[ -v "variant[$v]" ]] || { echo "ablate_mlagents: unknown variant '$v' (known: $order)" >&2; exit 2; }
done

. "$root/tools/parkrl_binary.sh"
mkdir -p "$out"

for v in $variants; do
  # The paper's run file with absolute paths and the variant's keys.
  sed -e "s|\.\./\.\./trainer/|$root/trainer/|" -e "s|\.\./rarlap.yaml|$root/scenarios/rarlap.yaml|" \
    -e "s|^name: .*|name: ablation_$v|" scenarios/runs/rarlap_ppo.yaml > "$out/$v.yaml"
  [[ -n $(keys "$v") ]] && echo "ppo: {$(keys "$v")}" >> "$out/$v.yaml"
  for ((s = first_seed; s < first_seed + seeds; ++s)); do
    run="$out/${v}_s$s"
    if [[ -f "$run/checkpoint/state.json" ]]; then
      "$PARKRL" train --resume --out "$run" --steps "$steps" --threads "$threads" >/dev/null
    else
      "$PARKRL" train --config "$out/$v.yaml" --seed "$s" --steps "$steps" --threads "$threads" --out "$run" --overwrite >/dev/null
    fi
    [[ -f "$run/eval/metrics.json" ]] ||
      "$PARKRL" eval --checkpoint "$run" --scenario scenarios/rarlap.yaml --episodes "$episodes" --seed 1000 \
        --out "$run/eval" --images 0 --overwrite >/dev/null
    echo "ablate_mlagents: $v seed $s done"
  done
done

# The table: per variant, the seeds' successes, their mean with a bootstrap
# interval over all episodes (parkrl compare), collisions and final distance.
for v in $variants; do
  args=()
  for ((s = first_seed; s < first_seed + seeds; ++s)); do args+=("$v=$out/${v}_s$s/eval/metrics.json"); done
  "$PARKRL" compare "${args[@]}" --out "$out/compare_$v.md" >/dev/null
done
described=()
for v in $variants; do described+=("$v=$(what "$v")"); done
python3 - "$out" "$first_seed" "$seeds" "${described[@]}" <<'PY' > "$out/ablation.md.tmp"
import json, sys
out, first, seeds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
what = dict(arg.split("=", 1) for arg in sys.argv[4:])
variants = list(what)
print(f"| variant | the change against the faithful preset | success % per seed | mean success % (95 % CI) | collision % | final distance (m) |")
print("|---|---|---|---|---|---|")
for v in variants:
    per = []
    for s in range(first, first + seeds):
        m = json.load(open(f"{out}/{v}_s{s}/eval/metrics.json"))
        per.append(100.0 * m["success_rate"])
    row = next(l for l in open(f"{out}/compare_{v}.md") if l.startswith(f"| {v} |"))
    cells = [c.strip() for c in row.strip().strip("|").split("|")]
    print(f"| {v} | {what[v]} | {' / '.join(f'{p:.1f}' for p in per)} | {cells[2]} | {cells[3]} | {cells[4]} |")
PY
mv "$out/ablation.md.tmp" "$out/ablation.md"
echo "ablate_mlagents: wrote $out/ablation.md (seeds $first_seed-$((first_seed + seeds - 1)) x $steps steps, $episodes episodes each)"
