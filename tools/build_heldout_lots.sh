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
#   yard: a 60 m two-way aisle of 3.0 m lanes (6 m, narrower than both) with
#   2 x 16 perpendicular bays of 2.6 x 4.9 m.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/tools/setup.sh"
. "$root/tools/lib/sumo_net.sh"  # net_of
# two_way DIR NAME LENGTH_M LANE_M: DIR/NAME.nod.xml and .edg.xml, a two-way street LENGTH_M long along x of
# one LANE_M wide lane each way (edges NAME_e, NAME_w).
two_way() {
  mkdir -p "$1"
  cat >"$1/$2.nod.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="w" x="0" y="0" type="dead_end"/>
    <node id="e" x="$3" y="0" type="dead_end"/>
</nodes>
XML
  cat >"$1/$2.edg.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="$2_e" from="w" to="e" numLanes="1" width="$4" speed="3"/>
    <edge id="$2_w" from="e" to="w" numLanes="1" width="$4" speed="3"/>
</edges>
XML
}
# areas_of DIR NAME ARGS...: DIR/NAME.add.xml, generateParkingAreas.py's parking areas along every edge of DIR/NAME.net.xml.
# (SUMO 1.15's script exits with status 1 after writing its file: the file is checked instead.)
areas_of() {
  local d=$1 n=$2
  shift 2
  rm -f "$d/$n.add.xml"
  (cd "$d" && /usr/bin/python3 "$SUMO_HOME/tools/generateParkingAreas.py" -n "$n.net.xml" -o "$n.add.xml" "$@" >/dev/null) || true
}
# build DIR NAME SPACES ARGS...: the net from DIR's nodes and edges, then SPACES spaces per edge from
# generateParkingAreas.py's ARGS (checked in its file), into DIR.
build() {
  local d=$1 n=$2 spaces=$3
  shift 3
  net_of "$d" "$n"
  areas_of "$d" "$n" "$@"
  grep -q "roadsideCapacity=\"$spaces\"" "$d/$n.add.xml"
  echo "built $d"
}
# Every edge gets a parking area (-p 1) of exactly 20 spaces, 2.7 m apart, 5.2 x 2.7 m, perpendicular (-a 90).
dir="$root/sumo_heldout/street"
two_way "$dir" street 75 3.5
build "$dir" street 20 -p 1 -L 2.7 -l 5.2 -w 2.7 -a 90 --min 20 --max 20 -s 3 --prefix ho
curb="$root/sumo_heldout/curb"
mkdir -p "$curb"
for f in nod edg; do cp "$dir/street.$f.xml" "$curb/curb.$f.xml"; done
build "$curb" curb 10 -p 1 -L 6.6 -l 6.6 -w 2.3 -a 0 --min 10 --max 10 -s 3 --prefix ho
# curb_kerbed: the curb lot as it is, and a 0.3 m curb (a parkrl.curb poly,
# 0.15 m high like the template's) behind each row of spaces, as the
# parallel template has: it tells "other dimensions" apart from "no curb"
# (docs/planner_free_parker.md, "Streets without curbs").
kerbed="$root/sumo_heldout/curb_kerbed"
mkdir -p "$kerbed"
for f in nod edg net; do cp "$curb/curb.$f.xml" "$kerbed/curb_kerbed.$f.xml"; done
sed -e 's|</additional>|    <poly id="kerb_south" type="parkrl.curb" color="gray" fill="1" shape="0,-6.1 75,-6.1 75,-5.8 0,-5.8"/>\
    <poly id="kerb_north" type="parkrl.curb" color="gray" fill="1" shape="0,5.8 75,5.8 75,6.1 0,6.1"/>\
</additional>|' "$curb/curb.add.xml" >"$kerbed/curb_kerbed.add.xml"
grep -q 'kerb_north' "$kerbed/curb_kerbed.add.xml"
echo "built $kerbed"
yard="$root/sumo_heldout/yard"
two_way "$yard" yard 60 3.0
build "$yard" yard 16 -p 1 -L 2.6 -l 4.9 -w 2.6 -a 90 --min 16 --max 16 -s 3 --prefix ho
