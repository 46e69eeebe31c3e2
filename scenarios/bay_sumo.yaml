# The bay lot with occupancy from a real SUMO run: vehicles arrive (Poisson,
# 60/h), park about 30 minutes and leave; each scenario takes one of 16
# snapshots after a 30-minute warm-up.
name: bay_sumo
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
