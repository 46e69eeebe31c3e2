# bay_normal with moving traffic (docs/traffic.md): 4-8 cars that SUMO
# drives down the aisle while the car parks; those in the car's own lane
# start ahead of it, the others enter the aisle in the first 15 s.
name: bay_traffic
lot: {dir: ../sumo_net/bay}
slots: {width_m: [2.79, 3.14]}
occupancy: {source: random, probability: 0.5}
obstacles: {count: 3, size_m: [0.4, 0.8]}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
traffic: {source: sumo, vehicles: [4, 8], departures_s: [0, 15], speed_m_s: [2, 3]}
