# Curbside parallel parking (sumo_net/parallel): roadside spaces on the
# south curb, explicit spaces on the north curb.
name: parallel
lot: {dir: ../sumo_net/parallel}
occupancy: {source: random, probability: 0.6}
parked_cars: {length_m: [4.2, 4.8], width_m: [1.7, 1.9], lateral_jitter_m: 0.1, longitudinal_jitter_m: 0.4, heading_jitter_deg: 2, flip_probability: 0}
target: {choose: any_free}
start: {mode: lane, distance_m: [8, 14], lateral_m: [-0.2, 0.2], heading_noise_deg: 3}
vehicle: passenger
direction: reverse
