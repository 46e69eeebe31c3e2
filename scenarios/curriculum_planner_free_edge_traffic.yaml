# The levels of curriculum_planner_free_edge_half.yaml and two with moving
# traffic that SUMO drives, bay_traffic and parallel_traffic
# (scenarios/runs/planner_free_masked_velocities.yaml).
name: planner_free_edge_traffic
mode: sampled
warmup_episodes: 300
focus_share: 0.15
window_episodes: 250
lessons:
  - name: bay_easy
    scenario: bay_easy.yaml
    target_success: 0.99
  - name: bay
    scenario: bay.yaml
    target_success: 0.97
  - name: bay_normal
    scenario: bay_normal.yaml
    target_success: 0.97
  - name: bay_complex
    scenario: bay_complex.yaml
    target_success: 0.93
  - name: angled
    scenario: angled.yaml
    target_success: 0.97
  - name: bay_open
    scenario: bay.yaml
    set: {lot: {walls: false}}
    target_success: 0.97
  - name: bay_narrow
    scenario: bay.yaml
    set: {lot: {walls: false}, slots: {aisle_offset_m: [-2.5, 0]}}
    target_success: 0.97
  - name: parallel_normal_path
    scenario: parallel_normal.yaml
    set: {start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.97
  - name: parallel_normal
    scenario: parallel_normal.yaml
    target_success: 0.95
  - name: parallel_complex_path
    scenario: parallel_complex.yaml
    set: {start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.95
  - name: parallel_complex
    scenario: parallel_complex.yaml
    target_success: 0.90
  - name: bay_narrow_path
    scenario: bay.yaml
    set: {lot: {walls: false}, slots: {aisle_offset_m: [-2.5, 0]}, start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.97
  - name: parallel_open
    scenario: parallel_normal.yaml
    set: {lot: {curbs: false}}
    target_success: 0.95
  - name: bay_traffic
    scenario: bay_traffic.yaml
    target_success: 0.97
  - name: parallel_traffic
    scenario: parallel_traffic.yaml
    target_success: 0.95
