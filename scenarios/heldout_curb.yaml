# A lot no run trains on (sumo_heldout/, tools/build_heldout_lots.sh): the
# held-out street with 2 x 10 parallel roadside spaces of 6.6 x 2.3 m from
# SUMO's generateParkingAreas.py, half of them taken, either way in. Compare
# with parallel_normal.
name: heldout_curb
lot: {dir: ../sumo_heldout/curb}
occupancy: {source: random, probability: 0.5}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: either
