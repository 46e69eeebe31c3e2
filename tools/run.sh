#!/usr/bin/env bash
# The README's main job, end to end on the shipped default scenario: build;
# generate seeded lots from the default SUMO template (bird's-eye previews,
# SUMO exports) and the paper's scene; train the default full-mode policy
# (PPO, the pose reward, the reverse curriculum) for a budget that fits a few
# minutes on 2 cores; evaluate it on held-out seeds; render episodes, a
# montage, animations and learning curves; drive the Hybrid A* planner from
# the aisle lane for comparison; write runs/default/report.md.
#   PARKRL_RUN_STEPS=N tools/run.sh   # another training budget (default 1500000)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/build.sh"
. "$root/tools/setup.sh"
parkrl="${PARKRL_BUILD_DIR:-$root/build}/src/cli/parkrl"
steps=${PARKRL_RUN_STEPS:-1500000}
out="$root/runs/default"
mkdir -p "$out"
cd "$root"

# 1. Lots.
"$parkrl" generate --scenario scenarios/default.yaml --count 32 --seed 7 --out "$out/lots" --preview --export-sumo --overwrite
"$parkrl" generate --scenario scenarios/rarlap.yaml --count 1 --seed 1 --out "$out/rarlap" --preview --export-sumo --overwrite
"$parkrl" generate --scenario scenarios/bay_sumo.yaml --count 16 --seed 7 --out "$out/lots_sumo_occupancy" --preview --overwrite
# 2. The scripted driver, for reference.
"$parkrl" drive --controller scripted --scenario scenarios/bay_easy.yaml --mode full --episodes 8 --out "$out/drive_bay_easy" --overwrite >/dev/null
# 2b. The classical parker (Hybrid A* + tracker) from the aisle lane of the
#     default lot with parked cars, on the held-out seeds the policy meets.
"$parkrl" drive --controller planner --scenario scenarios/default.yaml --episodes 50 --seed 1000 \
  --out "$out/planner" --overwrite >/dev/null
"$parkrl" render --from "$out/planner" --episodes 16 --colour gear --out "$out/figures_planner" --overwrite
# 3. Training (the run folder is replaced: the job is the same every time).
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
# 6. The report.
{
  echo "# parkrl: the default run"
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
  echo "## The learned policy"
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
