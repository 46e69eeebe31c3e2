#!/usr/bin/env bash
# The README's main job, end to end on the shipped default scenario: build;
# generate seeded lots from the default SUMO template (bird's-eye previews,
# SUMO exports) and the paper's scene; evaluate the learned parker (the
# shipped checkpoint models/guided_parker: the guided observation, imitation
# of the route's tracker, then PPO) from the aisle lane of the default lot and
# the planner-free parker (models/planner_free_longer) on bay_normal, it and
# the masked one ($free_model below) on bay_complex, the masked one on
# parallel_normal and on a SUMO lot no run trains on, and both parkers on
# every tier beside the planner and the scripted driver (the report opens
# with them side by side); train a
# short guided run and a short planner-free run so that learning is seen;
# drive the Hybrid A* planner; train
# the pure policy (PPO, ego observation, the reverse curriculum); render
# montages, overlays, animations and learning curves; write
# runs/default/report.md.
#   PARKRL_RUN_STEPS=N tools/run.sh          # the pure policy's budget (default 1500000)
#   PARKRL_MODEL=runs/guided tools/run.sh    # another learned parker (a run folder)
#   PARKRL_TIER_EPISODES=N tools/run.sh      # episodes per tier and controller (default 20)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/build.sh"
. "$root/tools/setup.sh"
parkrl="${PARKRL_BUILD_DIR:-$root/build}/src/cli/parkrl"
steps=${PARKRL_RUN_STEPS:-1500000}
model=${PARKRL_MODEL:-models/guided_parker}
free_model=models/planner_free_masked_edge_half  # the planner-free parker the report sets beside it
# ... evaluated with its action mask set as it did not train with: a margin that grows with the car's speed
# and the lot's bounds from the map (docs/planner_free_parker.md, "The mask at evaluation"), and with seeded
# noise on its action after it has stood or shuttled on one spot for 4 s ("The stall escape").
free_flags="--mask margin_m=0.03,speed_margin_s=0.03,slot_speed_margin_s=0.04,lot_bounds=1 --stall-escape"
tier_episodes=${PARKRL_TIER_EPISODES:-20}
out="$root/runs/default"
mkdir -p "$out"
cd "$root"

# 1. Lots.
"$parkrl" generate --scenario scenarios/default.yaml --count 32 --seed 7 --out "$out/lots" --preview --export-sumo --overwrite
"$parkrl" generate --scenario scenarios/rarlap.yaml --count 1 --seed 1 --out "$out/rarlap" --preview --export-sumo --overwrite
"$parkrl" generate --scenario scenarios/bay_sumo.yaml --count 16 --seed 7 --out "$out/lots_sumo_occupancy" --preview --overwrite
"$parkrl" generate --scenario scenarios/bay_pedestrians.yaml --count 8 --seed 7 --out "$out/lots_pedestrians" --preview \
  --export-sumo --overwrite
# 2. The scripted driver, for reference.
"$parkrl" drive --controller scripted --scenario scenarios/bay_easy.yaml --mode full --episodes 8 --out "$out/drive_bay_easy" --overwrite >/dev/null
# 2b. The classical parker (Hybrid A* + tracker) from the aisle lane of the
#     default lot with parked cars, on the held-out seeds the policy meets.
"$parkrl" drive --controller planner --scenario scenarios/default.yaml --episodes 50 --seed 1000 \
  --out "$out/planner" --overwrite >/dev/null
"$parkrl" render --from "$out/planner" --episodes 16 --colour gear --out "$out/figures_planner" --overwrite
# 2c. The learned parker from the aisle lane of the default lot with parked
#     cars (the same held-out scenarios as the planner), then every tier
#     beside the planner and the scripted driver.
"$parkrl" eval --checkpoint "$model" --scenario scenarios/default.yaml --episodes 50 --seed 1000 --deterministic \
  --out "$out/guided" --images 0 --overwrite
"$parkrl" render --from "$out/guided" --episodes 16 --videos 2 --colour gear --overlay --out "$out/figures_guided" --overwrite
"$root/tools/benchmark_tiers.sh" --episodes "$tier_episodes" --seed 1000 --checkpoint "$model" --planner-free "$free_model" \
  --planner-free-flags "$free_flags" --feasibility 0 --out "$out/tiers"
# 2d. Learning happens: a short guided run (imitation of the route's
#     tracker, then PPO), evaluated on the default lot.
"$parkrl" train --config scenarios/runs/guided_short.yaml --out "$out/guided_short" --overwrite
"$parkrl" eval --checkpoint "$out/guided_short" --scenario scenarios/default.yaml --episodes 50 --seed 1000 --deterministic \
  --out "$out/guided_short_eval" --images 0 --overwrite
# 2e. The planner-free parker (models/planner_free_longer: no planner when it
#     decides) on bay_normal, the tier it was trained on, alone and with HOPE's shot.
"$parkrl" eval --checkpoint models/planner_free_longer --scenario scenarios/bay_normal.yaml --episodes 50 --seed 1000 \
  --deterministic --out "$out/planner_free" --images 0 --overwrite
"$parkrl" eval --checkpoint models/planner_free_longer --scenario scenarios/bay_normal.yaml --episodes 50 --seed 1000 \
  --deterministic --shot-assist --out "$out/planner_free_shot" --images 0 --overwrite
"$parkrl" render --from "$out/planner_free" --episodes 16 --colour gear --out "$out/figures_planner_free" --overwrite
# 2f. The narrow bays (bay_complex) without and with HOPE's action mask from the rays
#     ($free_model: the mask was on in its training), and the masked one on
#     parallel_normal and on heldout_street (a SUMO lot no run trains on).
"$parkrl" eval --checkpoint models/planner_free_longer --scenario scenarios/bay_complex.yaml --episodes 50 --seed 1000 \
  --deterministic --out "$out/planner_free_longer_bay_complex" --images 0 --overwrite
for tier in bay_complex parallel_normal heldout_street; do
  "$parkrl" eval --checkpoint "$free_model" --scenario "scenarios/$tier.yaml" --episodes 50 --seed 1000 \
    --deterministic $free_flags --out "$out/planner_free_masked_$tier" --images 0 --overwrite
done
"$parkrl" render --from "$out/planner_free_masked_parallel_normal" --episodes 16 --colour gear \
  --out "$out/figures_planner_free_parallel" --overwrite
#     A short planner-free run: the recipe of the stage that added the bays without
#     walls behind them (its bay_open level), from the checkpoint that had not seen them.
"$parkrl" train --config scenarios/runs/planner_free_masked_open.yaml --steps 204800 --out "$out/planner_free_short" \
  --overwrite
#     The same policy as an ONNX model, for runtimes outside parkrl (docs/python.md).
onnx_line=$("$parkrl" export --checkpoint models/planner_free_longer --onnx "$out/planner_free.onnx")
# 3. Training the pure policy (the run folder is replaced: the job is the same every time).
"$parkrl" train --config scenarios/runs/default.yaml --steps "$steps" --out "$out/train" --overwrite
# 4. Held-out evaluation on the first lesson's lot (the car starts in front of
#    a free bay of the empty bay lot) and on the aisle-lane start, which needs the
#    later lessons: the first shows what the budget learned, the second what it
#    has not yet.
"$parkrl" eval --checkpoint "$out/train" --scenario scenarios/bay_front.yaml --episodes 100 --seed 1000 --deterministic \
  --out "$out/eval" --images 0 --overwrite
"$parkrl" eval --checkpoint "$out/train" --scenario scenarios/bay_easy.yaml --episodes 50 --seed 1000 --deterministic \
  --out "$out/eval_lane" --images 0 --overwrite
# 5. Pictures.
"$parkrl" render --from "$out/eval" --episodes 16 --videos 3 --out "$out/figures" --overwrite
"$parkrl" render --curves "default=$out/train/progress.csv" --out "$out/curves" --overwrite
"$parkrl" render --curves "guided_short=$out/guided_short/progress.csv" --out "$out/curves_guided_short" --overwrite
# 6. The report. Every figure in its prose is read from the artefacts of the
#    run it describes (metrics.json, imitation.csv, config.yaml), not written in.
. "$root/tools/lib/artefacts.sh"  # metric_percent, progress_percent, progress_column
. "$root/tools/lib/tiers.sh"      # tier_names
# imitation_minutes RUN: the imitation's wall time in all, from its imitation.csv.
imitation_minutes() { tail -n +2 "$1/imitation.csv" | awk -F, '{ s += $6 } END { printf "%.1f", s / 60 }'; }
# total_steps RUN: the env steps RUN's config.yaml trained for.
total_steps() { sed -n 's/^total_steps: \([0-9]*\).*/\1/p' "$1/config.yaml"; }
model_ppo_steps=$(total_steps "$model")
guided_short_success=$(metric_percent "$out/guided_short_eval/metrics.json" success_rate)
guided_success=$(metric_percent "$out/guided/metrics.json" success_rate)
planner_free_success=$(metric_percent "$out/planner_free/metrics.json" success_rate)
planner_free_shot_success=$(metric_percent "$out/planner_free_shot/metrics.json" success_rate)
# tier_cell TIER CONTROLLER: "parked % (collisions %)" of the tiers run's CONTROLLER on TIER; "-" where it has no
# result.
tier_cell() {
  local m="$out/tiers/$1/$2/metrics.json"
  if [[ -f $m ]]; then echo "$(metric_percent "$m" success_rate) ($(metric_percent "$m" collision_rate))"; else echo "-"; fi
}
# rate_of RUN KEY [TIER]: a rate of RUN's evaluation on TIER (bay_complex), in %.
rate_of() { metric_percent "$out/${1}_${3:-bay_complex}/metrics.json" "$2"; }
short_steps=$(progress_column "$out/planner_free_short/progress.csv" step '$')
planner_free_steps=$(total_steps models/planner_free)
planner_free_longer_steps=$(total_steps models/planner_free_longer)
{
  echo "# parkrl: the default run"
  echo
  echo "## The parkers side by side"
  echo
  echo "Parked % (collisions %) on $tier_episodes held-out episodes per tier (seed 1000), from the aisle lane, the strict"
  echo "criterion (95 % of the footprint in the slot, within 5 deg, stopped), deterministic actions. The learned parker"
  echo "(\`$model\`) drives the planner's route: Hybrid A* plans at every reset and replan. The planner-free parker"
  echo "(\`$free_model\`, evaluated with \`$free_flags\`) calls no planner when it decides. The planner is"
  echo "Hybrid A* and its tracker."
  echo "Each cell comes from \`tiers/TIER/CONTROLLER/metrics.json\` of this run; the sections below say how each was made."
  echo
  echo "| tier | learned parker (the planner's route) | planner-free parker | planner |"
  echo "|---|---|---|---|"
  for t in "${tier_names[@]}"; do
    [[ $t == rarlap ]] && continue  # one fixed scene, whose car the planner-free parker was not trained for
    echo "| $t | $(tier_cell "$t" policy) | $(tier_cell "$t" planner_free) | $(tier_cell "$t" planner) |"
  done
  echo
  echo "## The learned parker parks from the aisle lane (\`scenarios/default.yaml\`: the bay lot half full)"
  echo
  echo "\`$model\`: the \`guided\` observation (the car's own, plus the planner's route ahead of it), imitation of the"
  echo "route's tracker on every tier (behaviour cloning, then DAgger; $(imitation_minutes "$model") min), then"
  echo "${model_ppo_steps:-?} env steps of PPO with the pose reward and its time cost (\`$model/config.yaml\`,"
  echo "docs/learned_parker.md); the time to park against the planner's is in the tiers section below."
  echo "The policy decides steering and speed at every step; 50 held-out scenarios (seed 1000), deterministic"
  echo "actions, the strict criterion (95 % of the footprint in the slot, within 5 deg, stopped)."
  echo
  sed -n '3,$p' "$out/guided/metrics.md"
  echo
  echo "16 held-out episodes, the path coloured by gear; then the 16 trajectories overlaid on the first one's lot"
  echo "(the lots differ in their parked cars, the lane starts show):"
  echo
  echo "![guided montage](figures_guided/montage.png)"
  echo
  echo "![guided overlay](figures_guided/overlay.png)"
  echo
  echo "Animations: [episode 0](figures_guided/episode_000.mp4), [episode 1](figures_guided/episode_001.mp4)."
  echo
  echo "### Every tier: the learned parker, the planner-free parker, the planner and the scripted driver"
  echo
  echo "$tier_episodes held-out episodes per tier and controller (the same scenarios for each); the 100-episode table is"
  echo "in docs/tiers/table.md."
  echo
  sed -n '/^| tier | controller/,/^$/p' "$out/tiers/table.md"
  echo "Time to park: decisions (0.1 s each) over the episodes both the planner and the learned parker parked:"
  echo
  sed -n '/^| tier | both parked/,/^$/p' "$out/tiers/table.md"
  echo
  echo "### Learning happens: a short guided run"
  echo
  echo "\`scenarios/runs/guided_short.yaml\`: imitation rounds (\`guided_short/imitation.csv\`: episodes driven, parked,"
  echo "decisions in the data, the actor's mean squared error), then a short PPO phase; evaluated like the shipped policy."
  echo "Here $(imitation_minutes "$out/guided_short") min of imitation park ${guided_short_success:-?} % of these scenarios; the shipped"
  echo "run's $(imitation_minutes "$model") min of imitation and its PPO phase, ${guided_success:-?} % (the section above):"
  echo
  echo '| round | episodes | parked | decisions | mse | s |'
  echo '|---|---|---|---|---|---|'
  tail -n +2 "$out/guided_short/imitation.csv" | awk -F, '{printf "| %s | %s | %s | %s | %.4f | %.0f |\n", $1==0 ? "cloning" : "DAgger " $1, $2, $3, $4, $5, $6}'
  echo
  sed -n '3,$p' "$out/guided_short_eval/metrics.md"
  echo
  echo "![guided short curves](curves_guided_short/learning_curves.png)"
  echo
  echo "## The planner-free parker (\`models/planner_free_longer\`: no planner when it decides)"
  echo
  echo "The \`slot\` observation (its own state, a 120-ray lidar, the target slot's corners from the map, the pose it"
  echo "last stood at), behaviour cloning of the standstill teacher ($(imitation_minutes models/planner_free) min), then"
  echo "${planner_free_steps:-?} env steps of PPO with the pose reward on bay_normal (\`models/planner_free\`), then"
  echo "${planner_free_longer_steps:-?} more at half the learning rate (docs/planner_free_parker.md)."
  echo "50 held-out scenarios of bay_normal (seed 1000), deterministic actions, the strict criterion:"
  echo "${planner_free_success:-?} % parked alone, ${planner_free_shot_success:-?} % with HOPE's Reeds-Shepp shot (\`--shot-assist\`):"
  echo
  sed -n '3,$p' "$out/planner_free/metrics.md"
  echo
  echo "![planner-free montage](figures_planner_free/montage.png)"
  echo
  echo "On the narrow bays of bay_complex (50 held-out scenarios, seed 1000), which it was not trained on, it parks"
  echo "$(rate_of planner_free_longer success_rate) % and collides in $(rate_of planner_free_longer collision_rate) %. With HOPE's action mask from the rays in the loop"
  echo "(\`env.action_mask\`: the speed capped to what the car can brake from within the free travel its lidar senses,"
  echo "a blocked command redirected to the nearest free arc; \`$free_model\`, trained on from it over"
  echo "the bay tiers, then angled started on the planner's path, the bay lot without its walls, parallel_normal with the"
  echo "mask's margin 0.03 m at the slot, aisles up to 2.5 m narrower, then parallel_complex and bay_easy too, then"
  echo "with the target slot's back edge from the map drawn into its low rays as a curb (\`env.map_slot_edge\`);"
  echo "evaluated with \`$free_flags\`: the mask's margin grows with the car's speed, it stops the car at the lot's bounds,"
  echo "and a car that has stood or shuttled on one spot for 4 s gets seeded noise on its action for 1.5 s;"
  echo "\`tools/train_planner_free.sh\` runs the whole chain)"
  echo "it parks $(rate_of planner_free_masked success_rate) %, collides in $(rate_of planner_free_masked collision_rate) % and leaves the lot in $(rate_of planner_free_masked out_of_bounds_rate) %."
  echo "On parallel_normal it parks $(rate_of planner_free_masked success_rate parallel_normal) % and collides in $(rate_of planner_free_masked collision_rate parallel_normal) % (50 held-out scenarios,"
  echo "seed 1000), and on heldout_street, a SUMO lot that no run trains on, $(rate_of planner_free_masked success_rate heldout_street) %"
  echo "($(rate_of planner_free_masked out_of_bounds_rate heldout_street) % out of bounds). parallel_normal, the path coloured by gear:"
  echo
  echo "![planner-free parallel montage](figures_planner_free_parallel/montage.png)"
  echo
  echo "A short run of the recipe that added those bays (\`scenarios/runs/planner_free_masked_open.yaml --steps 204800\`, from the"
  echo "checkpoint before it, which has never seen bays without a wall behind them): over ${short_steps:-?} env steps the training"
  echo "success on that new level goes from $(progress_percent "$out/planner_free_short/progress.csv" success_bay_open 1) % in the first logged window to"
  echo "$(progress_percent "$out/planner_free_short/progress.csv" success_bay_open '$') % in the last (\`planner_free_short/progress.csv\`, sampled actions)."
  echo
  echo "As an ONNX model (\`parkrl export\`, its actions checked against OpenCV's ONNX runtime by the tests):"
  echo "\`${onnx_line#wrote $out/}\`."
  echo
  echo "## The planner parks from the aisle lane (\`scenarios/default.yaml\`: the bay lot half full)"
  echo
  echo "\`parkrl drive --controller planner\`: Hybrid A* over Reeds-Shepp curves, driven by the ODE car through the env's"
  echo "actions (docs/planner.md); 50 held-out scenarios (seed 1000), the strict criterion."
  echo
  sed -n '3,$p' "$out/planner/metrics.md"
  echo
  echo "![planner montage](figures_planner/montage.png)"
  echo
  echo "## The pure policy: no route, the ego observation only"
  echo
  echo "\`tools/run.sh\` on $(date -u +%F): PPO in full mode (steering and signed speed, the pose reward: stop inside the"
  echo "slot, aligned) over \`scenarios/curriculum_full.yaml\` for $steps env steps; \`train/curriculum.log\` lists the lessons passed."
  echo
  sed -n '3,$p' "$out/eval/metrics.md"
  echo
  echo "Montage of 16 held-out episodes (border: green success, red collision, yellow timeout); the path is coloured by"
  echo "speed, white rings mark gear changes, grey outlines every 10 steps, the ray hits at the first and last step:"
  echo
  echo "![montage](figures/montage.png)"
  echo
  echo "Animations: [episode 0](figures/episode_000.mp4), [episode 1](figures/episode_001.mp4), [episode 2](figures/episode_002.mp4)."
  echo
  echo "![learning curves](curves/learning_curves.png)"
  echo
  echo "## From the aisle lane (\`scenarios/bay_easy.yaml\`, the curriculum's later lessons)"
  echo
  sed -n '3,$p' "$out/eval_lane/metrics.md"
} > "$out/report.md.tmp"
mv "$out/report.md.tmp" "$out/report.md"
echo "run: report in $out/report.md (metrics, montage, animations, learning curves)"
