# The reference paper's scene exactly (docs/rarlap/paper.md): six
# parked 1.8 x 4.5 m cars at their published poses, the target slot between
# the first two, the start pose and milestone from the lot's POIs, the
# paper's 4 x 2 m car and 10-ray layout.
name: rarlap
lot: {dir: ../sumo_net/rarlap}
occupancy: {source: pattern, pattern: "X.XXXXX"}
parked_cars:
  length_m: 4.5
  width_m: 1.8
  lateral_jitter_m: 0
  longitudinal_jitter_m: 0
  heading_jitter_deg: 0
  flip_probability: 0
target: {choose: id, id: row/target}
start: {mode: marker}
milestone: {mode: marker}
vehicle: rarlap
sensor: rarlap
direction: forward
