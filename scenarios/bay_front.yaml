# The first full-mode lesson: an empty bay lot with the car already in front
# of the target slot on its axis, 3-4.5 m out, facing in (within 10 deg):
# drive in, stop inside, aligned.
name: bay_front
lot: {dir: ../sumo_net/bay}
occupancy: {source: random, probability: 0.0}
target: {choose: any_free}
start: {mode: slot, distance_m: [3.0, 4.5], lateral_m: [-0.3, 0.3], heading_noise_deg: 10}
vehicle: passenger
sensor: rarlap
direction: forward
