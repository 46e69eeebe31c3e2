#!/usr/bin/env bash
# Rebuilds the SUMO lot templates in sumo_net/: writes the plain-XML sources
# (make_lot_sources.py) and builds each <lot>.net.xml with netconvert. The
# built files are committed; run this after changing a template.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/tools/setup.sh"
/usr/bin/python3 "$root/tools/make_lot_sources.py" "$root/sumo_net"
for dir in "$root"/sumo_net/*/; do
  lot=$(basename "$dir")
  # --offset.disable-normalization keeps the authored coordinates (netconvert
  # would otherwise shift the net to the origin). Run in the lot's folder, so
  # that the configuration netconvert echoes into the net names relative files.
  (cd "$dir" && netconvert --node-files "$lot.nod.xml" --edge-files "$lot.edg.xml" \
    --output-file "$lot.net.xml" --offset.disable-normalization true \
    --no-turnarounds true --output.street-names false --no-warnings true >/dev/null)
  echo "built $dir$lot.net.xml"
done
