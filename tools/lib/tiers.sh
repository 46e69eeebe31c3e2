# The tiers of the tiers table, in its order, for the scripts in tools/
# (sourced, not run): tools/benchmark_tiers.sh runs them, and the report of
# tools/run.sh lays its rows out by them. Each is scenarios/<tier>.yaml; the
# last six have moving traffic (docs/traffic.md), the two manoeuvres tiers
# with cars that pull out of spaces and take free ones, the last with
# pedestrians.
tier_names=(bay_easy bay bay_normal bay_complex angled parallel_normal parallel_complex parallel_extreme rarlap bay_sumo
  heldout_street heldout_curb heldout_curb_kerbed heldout_yard bay_traffic parallel_traffic bay_sumo_traffic
  bay_manoeuvres parallel_manoeuvres bay_pedestrians)
