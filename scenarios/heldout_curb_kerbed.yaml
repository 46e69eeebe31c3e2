# A lot no run trains on (sumo_heldout/curb_kerbed, tools/build_heldout_lots.sh):
# heldout_curb's street, SUMO's generateParkingAreas.py roadside spaces of
# 6.6 x 2.3 m, with a 0.3 m curb behind each row as the parallel template
# has. Beside heldout_curb it tells a new size apart from a missing curb
# (docs/planner_free_parker.md, "Streets without curbs").
name: heldout_curb_kerbed
lot: {dir: ../sumo_heldout/curb_kerbed}
occupancy: {source: random, probability: 0.5}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: either
