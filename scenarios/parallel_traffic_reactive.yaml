# parallel_traffic with reactive traffic (docs/traffic.md): the same vehicles, but
# each holds on its track while the car stands in its way ahead.
name: parallel_traffic_reactive
lot: {dir: ../sumo_net/parallel}
slots: {length_m: [5.86, 6.36]}
occupancy: {source: random, probability: 0.6}
obstacles: {count: 3, size_m: [0.4, 0.8]}
parked_cars: {length_m: [4.2, 4.8], width_m: [1.7, 1.9], lateral_jitter_m: 0.1, longitudinal_jitter_m: 0.4, flip_probability: 0}
target: {choose: any_free}
start: {mode: lane, distance_m: [8, 14], lateral_m: [-0.2, 0.2], heading_noise_deg: 3}
vehicle: passenger
direction: reverse
traffic: {source: sumo, vehicles: [4, 8], departures_s: [0, 15], speed_m_s: [4, 8], reactive: true}
