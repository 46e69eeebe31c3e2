# parallel_traffic with cars that park and unpark while the car parks
# (docs/traffic.md, "Parking manoeuvres"): besides the cars SUMO drives
# along the street, one or two parked cars pull out of their spaces and one
# or two cars drive in and take free ones.
name: parallel_manoeuvres
lot: {dir: ../sumo_net/parallel}
slots: {length_m: [5.86, 6.36]}
occupancy: {source: random, probability: 0.6}
obstacles: {count: 3, size_m: [0.4, 0.8]}
parked_cars: {length_m: [4.2, 4.8], width_m: [1.7, 1.9], lateral_jitter_m: 0.1, longitudinal_jitter_m: 0.4, flip_probability: 0}
target: {choose: any_free}
start: {mode: lane, distance_m: [8, 14], lateral_m: [-0.2, 0.2], heading_noise_deg: 3}
vehicle: passenger
direction: reverse
traffic: {source: sumo, vehicles: [4, 8], departures_s: [0, 15], speed_m_s: [4, 8],
          parking_manoeuvres: true, leaving: [1, 2], entering: [1, 2]}
