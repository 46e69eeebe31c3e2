# HOPE "Extreme" parallel level (docs/peers.md): slot length 5.29-5.59 m, 8 extra obstacles.
name: parallel_extreme
lot: {dir: ../sumo_net/parallel}
slots: {length_m: [5.29, 5.59]}
occupancy: {source: random, probability: 0.9}
obstacles: {count: 8, size_m: [0.4, 0.8]}
parked_cars: {length_m: [4.2, 4.6], width_m: [1.7, 1.85], lateral_jitter_m: 0.1, longitudinal_jitter_m: 0.2, flip_probability: 0}
target: {choose: any_free}
start: {mode: lane, distance_m: [8, 16], lateral_m: [-0.2, 0.2], heading_noise_deg: 5}
vehicle: passenger
direction: reverse
