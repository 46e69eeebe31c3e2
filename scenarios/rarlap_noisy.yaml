# The paper's scene with the start moved up to 0.5 m and turned up to 5 deg:
# a held-out test of policies trained on the fixed scene (the paper has one
# start pose, so its held-out seeds would all be the same episode).
name: rarlap_noisy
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
start: {mode: marker, position_noise_m: 0.5, heading_noise_deg: 5}
milestone: {mode: marker}
vehicle: rarlap
sensor: rarlap
direction: forward
