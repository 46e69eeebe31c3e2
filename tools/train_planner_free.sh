#!/usr/bin/env bash
# The shipped planner-free parker from nothing, by one command: the chain of
# run files that made models/planner_free ... models/planner_free_masked_*
# (docs/planner_free_parker.md, "Training it by one command"), each stage
# started from the one before it in the same folder, then the last stage's
# checkpoint measured on the bay tiers, angled and parallel_normal (held-out seed, strict criterion,
# deterministic actions).
#   tools/train_planner_free.sh [--out runs/planner_free_chain] [--from STAGE] [--to STAGE]
#                               [--steps N] [--stage-steps STAGE=N]... [--episodes 100] [--seed 1000] [--overwrite]
# --from STAGE starts the chain there, from the shipped checkpoint of the
# stage before it (models/); --steps N trains every stage for N env steps
# (a quick check of the chain, not the shipped parker); --stage-steps STAGE=N
# (repeatable) trains that stage for N steps instead, so that a shorter chain
# can keep the steps where its figures are made. The seeds are the run
# files', so a run gives the same bytes as another with the same flags.
# Writes OUT/<stage>/ (a run folder each) and OUT/summary.md.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/runs/planner_free_chain" from="" to="" steps="" episodes=100 seed=1000 overwrite=0
declare -A stage_steps=()
stage_steps_flags=""
while (($#)); do
  case $1 in
    --out) out=$2; shift 2 ;;
    --from) from=$2; shift 2 ;;
    --to) to=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --stage-steps)
      if [[ ! ${2-} =~ ^([a-z_]+)=([1-9][0-9]*)$ ]]; then
        echo "train_planner_free: --stage-steps: expected STAGE=N (N a positive whole number), found '${2-}'" >&2; exit 2
      fi
      stage_steps[${BASH_REMATCH[1]}]=${BASH_REMATCH[2]}
      stage_steps_flags+=" --stage-steps $2"
      shift 2 ;;
    --episodes) episodes=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --overwrite) overwrite=1; shift ;;
    *) echo "train_planner_free: unknown option $1" >&2; exit 2 ;;
  esac
done
# Each stage: the checkpoint folder it writes (its name under models/) and
# the run file that trains it (scenarios/runs/).
stages=(planner_free planner_free_longer planner_free_masked planner_free_masked_longer
  planner_free_masked_explore planner_free_masked_explore_longer planner_free_masked_explore_more
  planner_free_masked_explore_wide planner_free_masked_explore_wider planner_free_masked_angled_path_wide
  planner_free_masked_open planner_free_masked_open_longer planner_free_masked_parallel_slot
  planner_free_masked_parallel_narrow planner_free_masked_parallel_narrow_longer planner_free_masked_parallel_more
  planner_free_masked_edge planner_free_masked_edge_spread planner_free_masked_edge_half)
declare -A run_file=([planner_free]=planner_free_ppo)
tiers=(bay_easy bay bay_normal bay_complex angled parallel_normal)
index_of() {
  local i
  for i in "${!stages[@]}"; do [[ ${stages[$i]} == "$1" ]] && { echo "$i"; return; }; done
  echo "train_planner_free: unknown stage '$1' (stages: ${stages[*]})" >&2
  exit 2
}
first=0 last=$((${#stages[@]} - 1))
[[ -n $from ]] && first=$(index_of "$from")
[[ -n $to ]] && last=$(index_of "$to")
for stage in "${!stage_steps[@]}"; do index_of "$stage" >/dev/null; done
if ((first > last)); then echo "train_planner_free: --from $from comes after --to $to" >&2; exit 2; fi
if [[ -n $steps && ! $steps =~ ^[1-9][0-9]*$ ]]; then echo "train_planner_free: --steps: not a positive whole number: '$steps'" >&2; exit 2; fi
if [[ ! $episodes =~ ^[0-9]+$ ]] || ((episodes > 10000)); then
  echo "train_planner_free: --episodes must be a whole number in [0, 10000], found '$episodes'" >&2; exit 2
fi
if [[ ! $seed =~ ^[0-9]+$ ]]; then echo "train_planner_free: --seed: not a whole number: '$seed'" >&2; exit 2; fi
if [[ -e $out && $overwrite == 0 ]]; then echo "train_planner_free: $out exists (--overwrite replaces it)" >&2; exit 2; fi

. "$root/tools/parkrl_binary.sh"
# OpenMP threads that wait sleep instead of spinning, so that the thread
# making the envs' next scenarios gets their core (docs/architecture.md,
# "Scenarios made ahead"): 0.78 of the time against 0.86 on these runs.
# Timing only; the bytes are the same.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
. "$root/tools/lib/artefacts.sh"  # progress_column, metric_percent
# parkrl ARGS... with its output in log $1; a failure ends the chain with
# parkrl's own error line and exit status.
run_logged() {
  local log=$1 code=0
  shift
  "$PARKRL" "$@" >"$log" 2>&1 || code=$?
  if ((code != 0)); then
    echo "train_planner_free: $(grep -m1 'error' "$log" || tail -1 "$log") (log: $log)" >&2
    exit "$code"
  fi
}
rm -rf "$out"
mkdir -p "$out"
summary="$out/summary.md"
{
  echo "# The planner-free parker's training chain"
  echo
  echo "\`tools/train_planner_free.sh$([[ -n $from ]] && echo " --from $from")$([[ -n $to ]] && echo " --to $to")$([[ -n $steps ]] && echo " --steps $steps")$stage_steps_flags\`, $(date -u +%Y-%m-%d)."
  echo
  echo "| stage | run file | starts from | env steps | wall time (min) | training success, last window |"
  echo "|---|---|---|---|---|---|"
} >"$summary"
previous=""
((first > 0)) && previous="$root/models/${stages[$((first - 1))]}"
for ((i = first; i <= last; i++)); do
  stage=${stages[$i]}
  file="scenarios/runs/${run_file[$stage]:-$stage}.yaml"
  args=(train --config "$file" --out "$out/$stage")
  [[ -n $previous ]] && args+=(--init-from "$previous")
  stage_n=${stage_steps[$stage]:-$steps}
  [[ -n $stage_n ]] && args+=(--steps "$stage_n")
  echo "train_planner_free: stage $((i + 1)) of ${#stages[@]}: $stage ($file)" >&2
  run_logged "$out/$stage.log" "${args[@]}"
  tail -1 "$out/$stage.log" >&2
  # progress.csv's last row, its columns found by the header's names.
  # (Read into variables first: a reader's failure in an assignment ends the chain, inside printf's arguments it would not.)
  progress="$out/$stage/progress.csv"
  logged_steps=$(progress_column "$progress" step '$')
  wall_s=$(progress_column "$progress" wall_s '$')
  success=$(progress_column "$progress" success_rate '$')
  starts_from=imitation
  [[ -n $previous ]] && starts_from="\`${previous#"$root"/}\`"
  printf '| %s | `%s` | %s | %d | %.1f | %.2f |\n' "$stage" "$file" "$starts_from" "$logged_steps" \
    "$(awk -v s="$wall_s" 'BEGIN { print s / 60 }')" "$success" >>"$summary"
  previous="$out/$stage"
done

if ((episodes > 0)); then
  {
    echo
    echo "\`${previous#"$root"/}\` on the bay tiers, angled and parallel_normal: $episodes held-out episodes (seed $seed), deterministic, strict criterion."
    echo
    echo "| tier | parked % | collisions % | out of bounds % | timeouts % |"
    echo "|---|---|---|---|---|"
  } >>"$summary"
  for t in "${tiers[@]}"; do
    run_logged "$out/eval_$t.log" eval --checkpoint "$previous" --scenario "scenarios/$t.yaml" --episodes "$episodes" \
      --seed "$seed" --deterministic --images 0 --out "$out/eval/$t"
    m="$out/eval/$t/metrics.json"
    parked=$(metric_percent "$m" success_rate)
    collided=$(metric_percent "$m" collision_rate)
    left=$(metric_percent "$m" out_of_bounds_rate)
    timed_out=$(metric_percent "$m" timeout_rate)
    echo "| $t | $parked | $collided | $left | $timed_out |" >>"$summary"
  done
fi
echo "train_planner_free: $summary" >&2
cat "$summary"
