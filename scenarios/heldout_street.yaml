# A lot no run trains on (sumo_heldout/, built by tools/build_heldout_lots.sh
# with SUMO's netconvert and generateParkingAreas.py): a 7 m street with 40
# perpendicular 2.7 x 5.2 m roadside bays, half of them taken. Compare with
# bay_normal (the bay template, half full, 2.79-3.14 m slots, 3 obstacles).
name: heldout_street
lot: {dir: ../sumo_heldout/street}
occupancy: {source: random, probability: 0.5}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
