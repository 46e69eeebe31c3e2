#!/usr/bin/env bash
# Builds the held-out lots in sumo_heldout/: lots that no training run sees
# (they are not in sumo_net/, and no curriculum names them), made with SUMO's
# own tools at other dimensions than the templates, to measure how the
# learned parker generalises (docs/learned_parker.md). The built files are
# committed; this script documents and repeats how they were made.
#   street: a 75 m two-way street with 3.5 m lanes (the bay template's aisle
#   is 6.5 m wide, this one 7 m), and 2 x 20 perpendicular roadside bays of
#   2.7 x 5.2 m (the template's: 2.5 x 5.0) from generateParkingAreas.py.
#   curb: the same street with 2 x 10 parallel roadside spaces of 6.6 x 2.3 m
#   (the parallel template's: 6.0 x 2.2).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/tools/setup.sh"
dir="$root/sumo_heldout/street"
mkdir -p "$dir"
cat >"$dir/street.nod.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="w" x="0" y="0" type="dead_end"/>
    <node id="e" x="75" y="0" type="dead_end"/>
</nodes>
XML
cat >"$dir/street.edg.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="street_e" from="w" to="e" numLanes="1" width="3.5" speed="3"/>
    <edge id="street_w" from="e" to="w" numLanes="1" width="3.5" speed="3"/>
</edges>
XML
netconvert --node-files "$dir/street.nod.xml" --edge-files "$dir/street.edg.xml" --output-file "$dir/street.net.xml" \
  --offset.disable-normalization true --no-turnarounds true --output.street-names false --no-warnings true >/dev/null
# Every edge gets a parking area (-p 1) of exactly 20 spaces, 2.7 m apart, 5.2 x 2.7 m, perpendicular (-a 90).
# (SUMO 1.15's script exits with status 1 after writing its file: the file is checked instead.)
rm -f "$dir/street.add.xml"
/usr/bin/python3 "$SUMO_HOME/tools/generateParkingAreas.py" -n "$dir/street.net.xml" -o "$dir/street.add.xml" \
  -p 1 -L 2.7 -l 5.2 -w 2.7 -a 90 --min 20 --max 20 -s 3 --prefix ho >/dev/null || true
grep -q 'roadsideCapacity="20"' "$dir/street.add.xml"
echo "built $dir"
curb="$root/sumo_heldout/curb"
mkdir -p "$curb"
for f in nod edg net; do cp "$dir/street.$f.xml" "$curb/curb.$f.xml"; done
rm -f "$curb/curb.add.xml"
/usr/bin/python3 "$SUMO_HOME/tools/generateParkingAreas.py" -n "$curb/curb.net.xml" -o "$curb/curb.add.xml" \
  -p 1 -L 6.6 -l 6.6 -w 2.3 -a 0 --min 10 --max 10 -s 3 --prefix ho >/dev/null || true
grep -q 'roadsideCapacity="10"' "$curb/curb.add.xml"
echo "built $curb"
