# The full-mode levels sampled as HOPE does (docs/peers.md): after 300 episodes
# spread evenly, half the episodes go to the level furthest below its target
# success rate over its last 250 results, so the easy levels keep being
# replayed while the hard ones are learnt.
name: full_sampled
mode: sampled
warmup_episodes: 300
focus_share: 0.5
window_episodes: 250
lessons:
  - name: bay_front
    scenario: bay_front.yaml
    target_success: 0.95
  - name: bay_front_turn
    scenario: bay_front.yaml
    set: {occupancy: {probability: 0.4}, start: {distance_m: [5, 9], lateral_m: [-1.5, 1.5], heading_noise_deg: 75}}
    target_success: 0.9
  - name: bay_front_aisle
    scenario: bay_front.yaml
    set: {occupancy: {probability: 0.2}, start: {distance_m: [2.5, 4.5], lateral_m: [-9, 9], heading_noise_deg: 180}}
    target_success: 0.8
  - name: bay_lane_near
    scenario: bay_easy.yaml
    set: {start: {distance_m: [4, 8]}}
    target_success: 0.8
  - name: bay_lane_empty
    scenario: bay_easy.yaml
    target_success: 0.8
  - name: bay_half
    scenario: bay.yaml
    target_success: 0.7
