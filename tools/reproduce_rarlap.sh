#!/usr/bin/env bash
# Reproduces the RARLAP paper's deployment table (docs/rarlap/paper.md):
# PPO and SAC, each with GOR, DPR and MAR, on the paper's scene with the
# paper's ML-Agents settings, N seeds each; evaluates every run, compares MAR
# with GOR and DPR (Welch's t, Cohen's d) and writes runs/rarlap/table.md with
# learning curves and trajectory overlays.
#
#   tools/reproduce_rarlap.sh [--seeds N] [--steps N] [--sac-steps N] [--episodes N] [--algos "ppo sac"]
#                             [--ppo-run FILE] [--sac-run FILE] [--jobs N] [--out DIR] [--train-only]
#
# --ppo-run / --sac-run: the run files (default scenarios/runs/rarlap_ppo.yaml
# and rarlap_sac.yaml; e.g. rarlap_ppo_unclipped_clamped.yaml), trained with
# each of the three rewards.
#
# The defaults are the paper's budget: 5 seeds, 2,000,000 steps for PPO and
# for SAC. PPO runs 2M steps in about 4 minutes here, SAC about 30 (~1,160
# env steps/s alone on 2 cores), so the default takes about 8.5 hours; `--sac-steps 160000`
# or `--algos ppo` make it an hour. --jobs 2 trains two runs at a time on one
# thread each (logs in OUT/logs/): SAC then makes ~880 steps/s per run,
# ~1,760 together, and the whole table takes about 5.5 hours. Finished runs
# are kept: a run folder that exists is resumed (and returns at once when it
# is complete), so the script can be stopped and started again.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

seeds=5
ppo_steps=2000000    # the paper's budget; --steps sets both
sac_steps=2000000
episodes=200
algos="ppo sac"
out="$root/runs/rarlap"
train_only=0
jobs=1
ppo_run=scenarios/runs/rarlap_ppo.yaml
sac_run=scenarios/runs/rarlap_sac.yaml
while (($#)); do
  case "$1" in
    --seeds) seeds=$2; shift 2 ;;
    --steps) ppo_steps=$2; sac_steps=$2; shift 2 ;;
    --sac-steps) sac_steps=$2; shift 2 ;;
    --episodes) episodes=$2; shift 2 ;;
    --algos) algos=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --ppo-run) ppo_run=$2; shift 2 ;;
    --sac-run) sac_run=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --train-only) train_only=1; shift ;;
    -h|--help) sed -n 2,22p "$0"; exit 0 ;;
    *) echo "reproduce_rarlap: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "reproduce_rarlap: --jobs must be a positive integer, not '$jobs'" >&2; exit 2; }
resolve() {  # a run file named from here or from the repository root (the script works there)
  if [[ -f $1 ]]; then realpath "$1"; elif [[ -f $root/$1 ]]; then echo "$root/$1"
  else echo "reproduce_rarlap: run file '$1' not found" >&2; return 2; fi
}
ppo_run=$(resolve "$ppo_run") || exit 2
sac_run=$(resolve "$sac_run") || exit 2
. "$root/tools/parkrl_binary.sh"
mkdir -p "$out"

train() {  # algo reward seed steps [train flags]
  local run="$out/$1_$2_s$3"
  if [[ -f "$run/checkpoint/state.json" ]]; then
    "$PARKRL" train --resume --out "$run" --steps "$4" "${@:5}"
  else
    local config=$ppo_run; [[ $1 == sac ]] && config=$sac_run
    "$PARKRL" train --config "$config" --reward "$2" --seed "$3" --steps "$4" --out "$run" --overwrite "${@:5}"
  fi
}

for algo in $algos; do
  [[ $algo == ppo || $algo == sac ]] || { echo "reproduce_rarlap: unknown algorithm '$algo' (ppo, sac)" >&2; exit 2; }
done
runs=()  # "algo reward seed steps", in the table's order
for algo in $algos; do
  steps=$ppo_steps; [[ $algo == sac ]] && steps=$sac_steps
  for reward in mar gor dpr; do
    for ((s = 1; s <= seeds; ++s)); do runs+=("$algo $reward $s $steps"); done
  done
done
if ((jobs == 1)); then
  for r in "${runs[@]}"; do train $r; done
else
  # A queue that `jobs` workers take runs from: whichever finishes first takes
  # the next, so short PPO runs and long SAC runs share the cores evenly. One
  # thread per run: the bytes do not depend on the thread count.
  mkdir -p "$out/logs"
  export -f train
  export out PARKRL ppo_run sac_run
  printf '%s\n' "${runs[@]}" |
    xargs -P "$jobs" -L 1 bash -c 'set -euo pipefail; echo "reproduce_rarlap: training $1 $2 seed $3"
      train "$@" --threads 1 > "$out/logs/$1_$2_s$3.log" 2>&1 ||
      { echo "reproduce_rarlap: $1 $2 seed $3 failed, see $out/logs/$1_$2_s$3.log" >&2; exit 255; }' _ ||
    { echo "reproduce_rarlap: training stopped (a run failed)" >&2; exit 1; }
fi
((train_only)) && exit 0

# Evaluation: the paper's scene with sampled actions (as ML-Agents deploys a
# policy; the scene has one start pose, so deterministic actions would give one
# episode 200 times), and the perturbed scene with deterministic actions.
for run in $(for a in $algos; do for r in mar gor dpr; do for ((s = 1; s <= seeds; ++s)); do echo "$out/${a}_${r}_s$s"; done; done; done); do
  "$PARKRL" eval --checkpoint "$run" --scenario scenarios/rarlap.yaml --episodes "$episodes" --seed 1000 \
    --out "$run/eval" --images 0 --overwrite >/dev/null
  "$PARKRL" eval --checkpoint "$run" --scenario scenarios/rarlap_noisy.yaml --episodes "$episodes" --seed 2000 \
    --deterministic --out "$run/eval_noisy" --images 0 --overwrite >/dev/null
done

# The report: the paper's rows and parkrl's in one table (compare's group
# rows have the same leading columns), the Welch tests on evaluation returns
# and on the logged training returns (the paper's), curves and overlays.
groups() {  # kind (eval | eval_noisy | progress.csv) algo
  local args=()
  for reward in mar gor dpr; do
    for ((s = 1; s <= seeds; ++s)); do
      if [[ $1 == progress.csv ]]; then args+=("$2-${reward^^}=$out/$2_${reward}_s$s/progress.csv")
      else args+=("$2-${reward^^}=$out/$2_${reward}_s$s/$1/metrics.json"); fi
    done
  done
  printf '%s\n' "${args[@]}"
}
rows() { grep '^| [a-z]*-[A-Z]* |' "$1"; }        # the group rows of a compare table
tests() { sed -n '/^| comparison/,$p' "$1"; }      # its comparisons
each() {  # kind: the group rows (or comparisons) of every algorithm run, one header
  local first=1
  for algo in $algos; do
    if [[ $1 == rows ]]; then rows "$out/compare_${algo}_$2.md"
    elif ((first)); then tests "$out/compare_${algo}_$2.md"
    else tests "$out/compare_${algo}_$2.md" | tail -n +3; fi
    first=0
  done
}
for algo in $algos; do
  mapfile -t a < <(groups eval $algo); "$PARKRL" compare --all-pairs "${a[@]}" --out "$out/compare_${algo}_eval.md" >/dev/null
  mapfile -t a < <(groups eval_noisy $algo); "$PARKRL" compare --all-pairs "${a[@]}" --out "$out/compare_${algo}_noisy.md" >/dev/null
  mapfile -t a < <(groups progress.csv $algo); "$PARKRL" compare --all-pairs "${a[@]}" --out "$out/compare_${algo}_training.md" >/dev/null
  curves=()
  for reward in mar gor dpr; do
    for ((s = 1; s <= seeds; ++s)); do curves+=("${reward}_s$s=$out/${algo}_${reward}_s$s/progress.csv"); done
  done
  "$PARKRL" render --curves "${curves[@]}" --out "$out/figures_${algo}_curves" --overwrite >/dev/null
  "$PARKRL" render --from "$out/${algo}_mar_s1/eval" --episodes 50 --overlay --out "$out/figures_${algo}_mar_scene" --overwrite >/dev/null
  "$PARKRL" render --from "$out/${algo}_mar_s1/eval_noisy" --episodes 50 --overlay --videos 1 --out "$out/figures_${algo}_mar_noisy" --overwrite >/dev/null
done

header='| agent | runs | success % (95 % CI) | collision % | final distance (m) | training time (min) | steps/episode | return | IQM success % across runs | IQM return across runs | samples |'
rule='|---|---|---|---|---|---|---|---|---|---|---|'
{
  echo "# RARLAP reproduced by parkrl"
  echo
  echo "Made by \`tools/reproduce_rarlap.sh --seeds $seeds --steps $ppo_steps --sac-steps $sac_steps --episodes $episodes --algos \"$algos\" --ppo-run ${ppo_run#"$root"/} --sac-run ${sac_run#"$root"/}\` on $(date -u +%F)."
  echo "${algos^^} with the run files named above (by default the paper's ML-Agents settings as ML-Agents computes them: \`trainer/configs/rarlap_*.yaml\`, docs/rarlap/mlagents_fidelity.md), its scene (\`scenarios/rarlap.yaml\`),"
  echo "steering-only control at 2 m/s, success = the 0.4 m trigger, and parkrl's one change: the heading in eq. 1's third slot."
  echo "PPO trains $ppo_steps env steps, SAC $sac_steps (the paper: 2,000,000 each; only the algorithms in --algos run). $seeds seeds each."
  echo "Each run is evaluated on $episodes episodes; success, collision and final distance are averaged over the seeds' runs,"
  echo "the interval is a 95 % bootstrap over all their episodes, IQM is across seeds (rliable; with 3 or fewer seeds it is their mean)."
  echo "Training time is wall time on this machine ($(nproc) cores) and grows with anything else running on it."
  echo
  echo "## Deployment metrics: the paper's scene, sampled actions (as ML-Agents deploys)"
  echo
  echo "$header"; echo "$rule"
  echo "| paper PPO (ON-POM), MAR | 1 | 91 | 9 | 2.191 | 26.83 | 201 | | | | |"
  echo "| paper SAC (OFF-POM), MAR | 1 | 50 | 50 | 7.287 | 268.74 | 143 | | | | |"
  each rows eval
  echo
  echo "The paper's scene has one start pose; the perturbed scene (\`scenarios/rarlap_noisy.yaml\`: start moved up to 0.5 m / 5 deg) is a held-out test, deterministic actions:"
  echo
  echo "$header"; echo "$rule"
  each rows noisy
  echo
  echo "## Welch's t-tests on training returns (as the paper: the logged mean return, every 20,480 steps)"
  echo
  echo "The paper: PPO-MAR vs PPO-GOR t = 53.46 (d 2.39), PPO-MAR vs PPO-DPR t = 70.32 (d 3.14), PPO-DPR vs PPO-GOR t = -116.33 (d 5.20), SAC-MAR vs SAC-GOR t = 42.29 (d 1.89), SAC-MAR vs SAC-DPR t = 112.72 (d 5.04)."
  echo
  each tests training
  echo
  echo "## Welch's t-tests on evaluation returns (the paper's scene, sampled actions)"
  echo
  each tests eval
  echo
  echo "## Learning curves"
  echo
  for algo in $algos; do echo "![${algo^^}](figures_${algo}_curves/learning_curves.png)"; done
  echo
  echo "## Trajectories (MAR, seed 1; green success, red collision, yellow timeout)"
  echo
  for algo in $algos; do
    echo "${algo^^}, the paper's scene: ![${algo^^} scene](figures_${algo}_mar_scene/overlay.png) perturbed: ![${algo^^} noisy](figures_${algo}_mar_noisy/overlay.png)"
    echo
  done
  echo "Per-run metrics (the trigger next to the strict parked criterion, errors, path length, clearance): \`RUN/eval/metrics.md\`."
} > "$out/table.md.tmp"
mv "$out/table.md.tmp" "$out/table.md"
echo "reproduce_rarlap: wrote $out/table.md"
