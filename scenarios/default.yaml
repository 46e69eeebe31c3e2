# The default scenario of tools/run.sh: the bay lot with random occupancy.
name: default
lot: {dir: ../sumo_net/bay}
occupancy: {source: random, probability: 0.5}
parked_cars:
  length_m: [4.3, 4.9]
  width_m: [1.75, 1.95]
  lateral_jitter_m: 0.15
  longitudinal_jitter_m: 0.25
  heading_jitter_deg: 3
  flip_probability: 0.3
target: {choose: any_free}
start:
  mode: lane
  distance_m: [6, 12]
  lateral_m: [-0.3, 0.3]
  heading_noise_deg: 5
vehicle: passenger
sensor: rarlap
direction: forward
