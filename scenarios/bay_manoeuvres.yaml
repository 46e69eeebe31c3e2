# bay_traffic with cars that park and unpark while the car parks
# (docs/traffic.md, "Parking manoeuvres"): besides the cars SUMO drives
# down the aisle, one or two parked cars pull out of their bays and one or
# two cars drive in and take free ones.
name: bay_manoeuvres
lot: {dir: ../sumo_net/bay}
slots: {width_m: [2.79, 3.14]}
occupancy: {source: random, probability: 0.5}
obstacles: {count: 3, size_m: [0.4, 0.8]}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
traffic: {source: sumo, vehicles: [4, 8], departures_s: [0, 15], speed_m_s: [2, 3],
          parking_manoeuvres: true, leaving: [1, 2], entering: [1, 2]}
