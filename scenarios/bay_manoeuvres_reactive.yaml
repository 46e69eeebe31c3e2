# bay_manoeuvres with reactive traffic (docs/traffic.md): the same
# scenarios and vehicles, but each holds on its track while the car stands
# in its way (ahead of it, or behind one that backs out of a space).
name: bay_manoeuvres_reactive
lot: {dir: ../sumo_net/bay}
slots: {width_m: [2.79, 3.14]}
occupancy: {source: random, probability: 0.5}
obstacles: {count: 3, size_m: [0.4, 0.8]}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 14], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
traffic: {source: sumo, vehicles: [4, 8], departures_s: [0, 15], speed_m_s: [2, 3],
          parking_manoeuvres: true, leaving: [1, 2], entering: [1, 2], reactive: true}
