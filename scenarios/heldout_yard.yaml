# A lot no run trains on (sumo_heldout/, built by tools/build_heldout_lots.sh
# with SUMO's netconvert and generateParkingAreas.py): a 6 m two-way aisle
# (3.0 m lanes) with 32 perpendicular 2.6 x 4.9 m bays, half of them taken.
# Narrower between the rows than heldout_street (7 m) and the bay template
# (11.5 m between its rows).
name: heldout_yard
lot: {dir: ../sumo_heldout/yard}
occupancy: {source: random, probability: 0.5}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
