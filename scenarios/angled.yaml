# A one-way fishbone lot with 45-degree stalls (sumo_net/angled).
name: angled
lot: {dir: ../sumo_net/angled}
occupancy: {source: random, probability: 0.5}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 12], lateral_m: [-0.2, 0.2], heading_noise_deg: 3}
vehicle: passenger
direction: forward
