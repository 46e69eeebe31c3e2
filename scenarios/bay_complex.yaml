# HOPE "Complex" bay level (docs/peers.md): slot width 2.34-2.79 m, 5 extra
# obstacles, a busier lot and a narrower aisle.
name: bay_complex
lot: {dir: ../sumo_net/bay}
slots: {width_m: [2.34, 2.79], aisle_offset_m: [-0.5, 0]}
occupancy: {source: random, probability: 0.75}
obstacles: {count: 5, size_m: [0.4, 0.8]}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 18], lateral_m: [-0.3, 0.3], heading_noise_deg: 8}
vehicle: passenger
direction: forward
