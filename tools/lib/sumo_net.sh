# Building a lot's SUMO network for the scripts in tools/ (sourced, not run;
# SUMO's tools on the PATH, as tools/setup.sh puts them).

# net_of DIR NAME: DIR/NAME.net.xml from DIR/NAME.nod.xml and DIR/NAME.edg.xml.
# --offset.disable-normalization keeps the authored coordinates (netconvert
# would otherwise shift the net to the origin). It runs in DIR on relative
# names, so that the configuration netconvert echoes into the net names no
# machine's paths.
net_of() {
  (cd "$1" && netconvert --node-files "$2.nod.xml" --edge-files "$2.edg.xml" --output-file "$2.net.xml" \
    --offset.disable-normalization true --no-turnarounds true --output.street-names false --no-warnings true >/dev/null)
}
