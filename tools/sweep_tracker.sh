#!/usr/bin/env bash
# The planner's tracker swept for a fair planner row (docs/tiers/tracker_sweep.md):
# `parkrl drive --controller planner --tracker SETTINGS` for each line of
# settings below, on each tier, on a tuning seed that the tiers table does
# not use (its seed is 1000), with the strict criterion. Prints and writes
# OUT/table.md: per setting and tier the parked share and the decisions per
# episode (a timeout counts its limit).
#   tools/sweep_tracker.sh [--episodes 50] [--seed 2000] [--max-steps 600] [--jobs 1] [--out runs/tracker_sweep]
#                          [--tiers "bay_normal bay_complex angled parallel_normal parallel_complex"]
#                          [--settings "defaults|cruise_forward_m_s=2.0,decel_m_s2=1.2"]
# --settings replaces the list below ('|' between settings, "defaults" for none).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
episodes=50 seed=2000 max_steps=600 jobs=1 out="$root/runs/tracker_sweep" only=""
tiers="bay_normal bay_complex angled parallel_normal parallel_complex"
while (($#)); do
  case $1 in
    --episodes) episodes=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --max-steps) max_steps=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --tiers) tiers=$2; shift 2 ;;
    --settings) only=$2; shift 2 ;;
    *) echo "sweep_tracker: unknown option $1" >&2; exit 2 ;;
  esac
done
# The tracker's own defaults (plan/path_tracker.h), firmer braking, shorter
# cusp waits, faster cruising with firmer braking (the planner driver's
# settings since this sweep: "defaults", env/planner_driver.cpp), faster
# still, and everything at the env's limits (2.5 m/s, 2.5 m/s^2).
settings=(
  "cruise_forward_m_s=1.5,cruise_reverse_m_s=1.0,decel_m_s2=0.6"
  "cruise_forward_m_s=1.5,cruise_reverse_m_s=1.0,decel_m_s2=1.2"
  "cruise_forward_m_s=1.5,cruise_reverse_m_s=1.0,decel_m_s2=0.6,max_steer_wait_s=0.5"
  ""
  "cruise_forward_m_s=2.5,cruise_reverse_m_s=1.5,decel_m_s2=2.0,final_approach_m_s=1.0"
  "cruise_forward_m_s=2.5,cruise_reverse_m_s=1.5,decel_m_s2=2.0,final_approach_m_s=1.0,max_steer_wait_s=0.5"
  "cruise_forward_m_s=2.5,cruise_reverse_m_s=2.5,decel_m_s2=2.5,final_approach_m_s=1.0,max_steer_wait_s=0.5"
)
if [[ -n $only ]]; then
  IFS='|' read -ra settings <<<"$only"
  for i in "${!settings[@]}"; do [[ ${settings[$i]} == defaults ]] && settings[$i]=""; done
fi
. "$root/tools/parkrl_binary.sh"
. "$root/tools/lib/artefacts.sh"  # metric, metric_percent
read -ra tier_list <<<"$tiers"
mkdir -p "$out"
# drive's outputs for setting number $1 on tier $2 into $out/s$1/$2.
drive_one() {
  local i=$1 t=$2 flags=()
  [[ -n ${settings[$i]} ]] && flags=(--tracker "${settings[$i]}")
  "$PARKRL" drive --controller planner --scenario "scenarios/$t.yaml" --episodes "$episodes" --seed "$seed" \
    --max-steps "$max_steps" "${flags[@]}" --out "$out/s$i/$t" --overwrite >"$out/s$i/$t.log" 2>&1 ||
    echo "sweep_tracker: drive on $t failed (see $out/s$i/$t.log)" >&2
}
for i in "${!settings[@]}"; do
  mkdir -p "$out/s$i"
  for t in "${tier_list[@]}"; do
    while (($(jobs -rp | wc -l) >= jobs)); do wait -n; done
    drive_one "$i" "$t" &
  done
done
wait
{
  echo "The planner's tracker on $episodes episodes per tier (seed $seed), strict criterion: parked % / decisions per episode."
  echo
  printf '| settings |'; printf ' %s |' "${tier_list[@]}"; echo
  printf '|---'; printf '|---%.0s' "${tier_list[@]}"; echo '|'
  for i in "${!settings[@]}"; do
    printf '| %s |' "${settings[$i]:-defaults}"
    for t in "${tier_list[@]}"; do
      m="$out/s$i/$t/metrics.json"
      if [[ -f $m ]]; then
        printf ' %s / %.0f |' "$(metric_percent "$m" success_rate)" "$(metric "$m" steps_per_episode)"
      else
        printf ' failed |'
      fi
    done
    echo
  done
} >"$out/table.md"
cat "$out/table.md"
