#!/usr/bin/env bash
# The README's main job, end to end on the shipped default scenario. For now
# (the simulator and trainer are still to come): build, generate seeded lots
# from the default SUMO template with bird's-eye previews and SUMO exports,
# generate the paper's scene, and print where everything is.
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
echo "run: scenarios, previews and montages in $out (open $out/lots/montage.png)"
