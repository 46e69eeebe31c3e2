# bay_sumo with moving traffic (docs/traffic.md): the bay lot's occupancy
# from a real SUMO run (one of 16 snapshots of vehicles that arrive, park
# about 30 minutes and leave), then 4-8 cars that SUMO drives down the aisle
# while the car parks, as in bay_traffic.
name: bay_sumo_traffic
lot: {dir: ../sumo_net/bay}
occupancy:
  source: sumo
  demand:
    arrival_rate_per_h: 60
    duration_mean_s: 1800
    duration_std_s: 600
    warmup_s: 1800
    snapshot_interval_s: 120
    snapshots: 16
    vehicle_types:
      - {id: small, length_m: 3.9, width_m: 1.7, probability: 0.3}
      - {id: passenger, length_m: 4.6, width_m: 1.85, probability: 0.5}
      - {id: suv, length_m: 4.9, width_m: 1.95, probability: 0.2}
target: {choose: any_free}
start: {mode: lane, distance_m: [6, 12], lateral_m: [-0.3, 0.3], heading_noise_deg: 5}
vehicle: passenger
direction: forward
traffic: {source: sumo, vehicles: [4, 8], departures_s: [0, 15], speed_m_s: [2, 3]}
