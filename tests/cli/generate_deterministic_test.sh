#!/usr/bin/env bash
# Same seed -> byte-identical scenario files; a different seed differs;
# previews, montage and SUMO exports are written.
set -eu
parkrl=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$parkrl" generate --scenario "$src/scenarios/bay.yaml" --count 5 --seed 7 --out "$tmp/a" --preview --export-sumo >/dev/null
"$parkrl" generate --scenario "$src/scenarios/bay.yaml" --count 5 --seed 7 --out "$tmp/b" >/dev/null
"$parkrl" generate --scenario "$src/scenarios/bay.yaml" --count 5 --seed 8 --out "$tmp/c" >/dev/null
for i in 0 1 2 3 4; do
  cmp "$tmp/a/scenario_000$i.json" "$tmp/b/scenario_000$i.json"
  if cmp -s "$tmp/a/scenario_000$i.json" "$tmp/c/scenario_000$i.json"; then echo "seed 8 equals seed 7 at $i"; exit 1; fi
done
test -s "$tmp/a/montage.png" && test -s "$tmp/a/scenario_0004.png" && test -s "$tmp/a/manifest.json"
test -s "$tmp/a/scenario_0000_sumo/scenario_0000.add.xml"
echo "generate is deterministic"
