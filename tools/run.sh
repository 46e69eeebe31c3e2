#!/usr/bin/env bash
# The README's main job, end to end on the shipped default scenario. For now
# (the trainer is still to come): build, generate seeded lots from the
# default SUMO template with bird's-eye previews and SUMO exports, generate
# the paper's scene, park the scripted driver in the paper's scene and in
# the easy bay lots (episodes and images), and print where everything is.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/build.sh"
. "$root/tools/setup.sh"
parkrl="${PARKRL_BUILD_DIR:-$root/build}/src/cli/parkrl"
out="$root/runs/default"
mkdir -p "$out"
cd "$root"
"$parkrl" generate --scenario scenarios/default.yaml --count 32 --seed 7 --out "$out/lots" --preview --export-sumo --overwrite
"$parkrl" generate --scenario scenarios/rarlap.yaml --count 1 --seed 1 --out "$out/rarlap" --preview --export-sumo --overwrite
"$parkrl" generate --scenario scenarios/bay_sumo.yaml --count 16 --seed 7 --out "$out/lots_sumo_occupancy" --preview --overwrite
"$parkrl" drive --controller scripted --scenario scenarios/rarlap.yaml --mode rarlap --episodes 1 --out "$out/drive_rarlap_paper" --overwrite
"$parkrl" drive --controller scripted --scenario scenarios/rarlap.yaml --mode full --episodes 1 --out "$out/drive_rarlap_full" --overwrite
"$parkrl" drive --controller scripted --scenario scenarios/bay_easy.yaml --mode full --episodes 8 --out "$out/drive_bay_easy" --overwrite
echo "run: scripted episodes and images in $out/drive_*"
echo "run: scenarios, previews and montages in $out (open $out/lots/montage.png)"
