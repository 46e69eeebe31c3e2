# HOPE "Normal" bay level (docs/peers.md): slot width 2.79-3.14 m, 3 extra obstacles.
name: bay_normal
lot: {dir: ../sumo_net/bay}
slots: {width_m: [2.79, 3.14]}
occupancy: {source: random, probability: 0.5}
obstacles: {count: 3, size_m: [0.4, 0.8]}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
