# The full-mode curriculum (ML-Agents-style lessons, docs/peers.md). It starts as
# a reverse curriculum - the car already in front of the slot, facing in - and
# moves the start back to the aisle lane, then fills the lot, tightens the
# slots and changes template (bay, angled, parallel). A lesson ends when its
# smoothed success rate (the strict parked criterion) passes the threshold
# after at least min_episodes of its own episodes; every change is logged
# with its reason in RUN/curriculum.log.
name: full
mode: sequential
lessons:
  - name: bay_front
    scenario: bay_front.yaml
    completion: {measure: success_rate, threshold: 0.9, min_episodes: 300, smoothing: 0.98}
  - name: bay_front_far
    scenario: bay_front.yaml
    set: {occupancy: {probability: 0.3}, start: {distance_m: [4, 8], lateral_m: [-1, 1], heading_noise_deg: 30}}
    completion: {measure: success_rate, threshold: 0.8, min_episodes: 300, smoothing: 0.98}
  - name: bay_front_turn
    scenario: bay_front.yaml
    set: {occupancy: {probability: 0.4}, start: {distance_m: [5, 9], lateral_m: [-1.5, 1.5], heading_noise_deg: 75}}
    completion: {measure: success_rate, threshold: 0.7, min_episodes: 300, smoothing: 0.98}
  - name: bay_front_wide
    scenario: bay_front.yaml
    set: {occupancy: {probability: 0.2}, start: {distance_m: [3, 5], lateral_m: [-4, 4], heading_noise_deg: 110}}
    completion: {measure: success_rate, threshold: 0.6, min_episodes: 300, smoothing: 0.98}
  - name: bay_front_aisle
    scenario: bay_front.yaml
    set: {occupancy: {probability: 0.2}, start: {distance_m: [2.5, 4.5], lateral_m: [-9, 9], heading_noise_deg: 180}}
    completion: {measure: success_rate, threshold: 0.6, min_episodes: 300, smoothing: 0.98}
  - name: bay_lane_empty
    scenario: bay_easy.yaml
    completion: {measure: success_rate, threshold: 0.6, min_episodes: 300, smoothing: 0.98}
  - name: bay_lane_sparse
    scenario: bay_easy.yaml
    set: {occupancy: {probability: 0.25}, start: {distance_m: [10, 16]}}
    completion: {measure: success_rate, threshold: 0.6, min_episodes: 300, smoothing: 0.98}
  - name: bay_half
    scenario: bay.yaml
    set: {start: {distance_m: [8, 14]}}
    completion: {measure: success_rate, threshold: 0.5, min_episodes: 300, smoothing: 0.98}
  - name: angled_half
    scenario: angled.yaml
    completion: {measure: success_rate, threshold: 0.5, min_episodes: 300, smoothing: 0.98}
  - name: parallel_sparse
    scenario: parallel.yaml
    set: {occupancy: {probability: 0.3}, direction: either}
    completion: {measure: success_rate, threshold: 0.4, min_episodes: 300, smoothing: 0.98}
  - name: bay_normal
    scenario: bay_normal.yaml
    completion: {measure: success_rate, threshold: 0.4, min_episodes: 300, smoothing: 0.98}
  - name: bay_complex
    scenario: bay_complex.yaml
