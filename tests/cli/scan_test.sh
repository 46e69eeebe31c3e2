#!/usr/bin/env bash
# parkrl scan: writes a PCD file whose point count matches the printed hits;
# a bad vehicle YAML fails with one line, exit status 2, and writes nothing.
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
cd "$src"
out=$("$parkrl" scan --scenario scenarios/bay.yaml --seed 3 --sensor lidar64 --drive-steps 50 --pcd "$tmp/s.pcd")
code=$?
if [[ $code -ne 0 ]]; then echo "FAIL scan: exit $code"; fail=1; fi
hits=$(printf '%s\n' "$out" | grep -c '^  ray .* m  [^-]')
points=$(grep -a '^POINTS' "$tmp/s.pcd" | cut -d' ' -f2)
if [[ "$hits" != "$points" || "$hits" -lt 1 ]]; then echo "FAIL scan: $hits hits printed, $points PCD points"; fail=1; fi

printf 'preset: passenger\nchassis_mass_kg: -1500\n' > "$tmp/car.yaml"
err=$("$parkrl" scan --scenario scenarios/bay.yaml --vehicle "$tmp/car.yaml" --pcd "$tmp/bad.pcd" 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/car.yaml:2: key 'chassis_mass_kg': must be > 0, found -1500"
if [[ $code -ne 2 ]]; then echo "FAIL bad vehicle: exit $code, want 2"; fail=1; fi
if [[ "$err" != "$want" ]]; then echo "FAIL bad vehicle: got '$err' want '$want'"; fail=1; fi
if [[ -e "$tmp/bad.pcd" ]]; then echo "FAIL bad vehicle: a PCD was written"; fail=1; fi

printf 'preset: rarlap\nrange_m: 8\n' > "$tmp/sensor.yaml"
err=$("$parkrl" scan --scenario scenarios/bay.yaml --sensor "$tmp/sensor.yaml" 2>&1 >/dev/null)
code=$?
want="parkrl: error: $tmp/sensor.yaml:2: key 'range_m': is not a known key"
if [[ $code -ne 2 || "$err" != "$want" ]]; then echo "FAIL bad sensor: exit $code, got '$err' want '$want'"; fail=1; fi
exit $fail
