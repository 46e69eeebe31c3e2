#!/usr/bin/env bash
# Rebuilds the SUMO lot templates in sumo_net/: writes the plain-XML sources
# (make_lot_sources.py) and builds each <lot>.net.xml with netconvert. The
# built files are committed; run this after changing a template.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/tools/setup.sh"
. "$root/tools/lib/sumo_net.sh"  # net_of
/usr/bin/python3 "$root/tools/make_lot_sources.py" "$root/sumo_net"
for dir in "$root"/sumo_net/*/; do
  lot=$(basename "$dir")
  net_of "$dir" "$lot"
  echo "built $dir$lot.net.xml"
done
