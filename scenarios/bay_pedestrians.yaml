# bay_traffic with pedestrians (docs/traffic.md, "Pedestrians"): 4-8 cars
# that SUMO drives down the aisle as in bay_traffic, and 2-5 people that
# SUMO walks along the aisle's lanes, beside the bays' mouths, while the
# car parks. All of them replay their tracks and do not react to the car.
name: bay_pedestrians
lot: {dir: ../sumo_net/bay}
slots: {width_m: [2.79, 3.14]}
occupancy: {source: random, probability: 0.5}
obstacles: {count: 3, size_m: [0.4, 0.8]}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
traffic: {source: sumo, vehicles: [4, 8], departures_s: [0, 15], speed_m_s: [2, 3], pedestrians: [2, 5]}
