#!/usr/bin/env bash
# The tiers table: the scripted driver, the Hybrid A* planner, the guide (the
# guided observation's route and tracker: the expert the learned parker
# imitates) and (given --checkpoint RUN) a trained policy, (given
# --planner-free RUN) a planner-free policy, run with eval's
# --planner-free-flags (for example "--mask-redirect"), with --shot also
# each policy with the Reeds-Shepp shot near the slot, on every
# difficulty tier and the held-out lots (sumo_heldout/), on the same
# held-out scenarios (drive and eval --seed draw the same ones), with the
# strict parked criterion; plus the share of each tier's scenarios that the
# planner oracle (no margin, full lock, 100,000 expansions) finds no path for.
#   tools/benchmark_tiers.sh [--episodes 100] [--seed 1000] [--checkpoint runs/default/train] [--shot] [--out runs/tiers]
#                            [--planner-free RUN [--planner-free-flags "--mask-redirect"]]
#                            [--jobs 1] [--tiers "bay parallel_normal"]
# --jobs N runs N tiers at once (the figures are the same; the policy's wall
# time per episode is then measured under that load).
# Writes OUT/table.md (and OUT/<tier>/<controller>/ with every episode).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
episodes=100 seed=1000 checkpoint="" free="" free_flags="" shot=0 out="$root/runs/tiers" feasibility=100 max_steps=600 jobs=1 only=""
while (($#)); do
  case $1 in
    --episodes) episodes=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --checkpoint) checkpoint=$2; shift 2 ;;
    --planner-free) free=$2; shift 2 ;;
    --planner-free-flags) free_flags=$2; shift 2 ;;
    --shot) shot=1; shift ;;
    --out) out=$2; shift 2 ;;
    --feasibility) feasibility=$2; shift 2 ;;  # scenarios per tier for the oracle (0: skip)
    --max-steps) max_steps=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --tiers) only=$2; shift 2 ;;
    *) echo "benchmark_tiers: unknown option $1" >&2; exit 2 ;;
  esac
done
"$root/tools/build.sh" >/dev/null
. "$root/tools/setup.sh"
parkrl="${PARKRL_BUILD_DIR:-$root/build}/src/cli/parkrl"
. "$root/tools/lib/tiers.sh"  # tier_names
tiers=("${tier_names[@]}")
if [[ -n $only ]]; then read -ra tiers <<<"$only"; fi
cd "$root"
mkdir -p "$out"
# The episodes of the policy in run folder $3 on tier $1 into $out/$1/$2, with eval's flags $4...
run_policy() {
  local t=$1 name=$2 run=$3 start
  shift 3
  start=$(date +%s.%N)
  "$parkrl" eval --checkpoint "$run" --scenario "scenarios/$t.yaml" --episodes "$episodes" --seed "$seed" \
    --deterministic "$@" --out "$out/$t/$name" --images 0 --overwrite >"$out/$t/$name.log" 2>&1 ||
    echo "tiers: eval on $t failed (see $out/$t/$name.log)" >&2
  echo "$(date +%s.%N) $start $episodes" | awk '{printf "{\"wall_ms_per_episode\": %.3f}\n", 1000 * ($1 - $2) / $3}' >"$out/$t/${name}_time.json"
}
run_tier() {
  local t=$1 c
  echo "tiers: $t" >&2
  mkdir -p "$out/$t"
  for c in scripted planner guide; do
    "$parkrl" drive --controller "$c" --scenario "scenarios/$t.yaml" --episodes "$episodes" --seed "$seed" \
      --max-steps "$max_steps" --out "$out/$t/$c" --overwrite >"$out/$t/$c.log"
  done
  if [[ -n $checkpoint ]]; then
    run_policy "$t" policy "$checkpoint"
    if ((shot)); then run_policy "$t" policy_shot "$checkpoint" --shot-assist; fi
  fi
  if [[ -n $free ]]; then
    # shellcheck disable=SC2086 # the flags are words
    run_policy "$t" planner_free "$free" $free_flags
    # shellcheck disable=SC2086
    if ((shot)); then run_policy "$t" planner_free_shot "$free" $free_flags --shot-assist; fi
  fi
  if ((feasibility > 0)); then
    "$parkrl" plan --scenario "scenarios/$t.yaml" --seed 500000 --count "$feasibility" --oracle >"$out/$t/oracle.log"
  fi
}
running=0
for t in "${tiers[@]}"; do
  if ((running >= jobs)); then wait -n; running=$((running - 1)); fi
  run_tier "$t" &
  running=$((running + 1))
done
wait
shot_flag=()
if ((shot)); then shot_flag=(--shot); fi
"$parkrl" tiers --dir "$out" --episodes "$episodes" --seed "$seed" --max-steps "$max_steps" \
  ${checkpoint:+--checkpoint "$checkpoint"} ${free:+--planner-free "$free"} ${free_flags:+--planner-free-flags="$free_flags"} \
  "${shot_flag[@]}" "${tiers[@]}"
