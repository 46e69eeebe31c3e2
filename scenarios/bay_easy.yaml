# The easy bay level: an empty perpendicular-bay lot, the car starting on
# the aisle lane 12-16 m before a target anywhere. The first lesson of the
# full-mode curriculum, and the scene `parkrl drive --controller scripted`
# parks in.
name: bay_easy
lot: {dir: ../sumo_net/bay}
occupancy: {source: random, probability: 0.0}
target: {choose: any_free}
start: {mode: lane, distance_m: [12, 16], lateral_m: [-0.2, 0.2], heading_noise_deg: 3}
vehicle: passenger
sensor: rarlap
direction: forward
