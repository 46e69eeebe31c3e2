# The levels of curriculum_planner_free_edge_half.yaml and the narrow-aisle
# bays 4.7-5.0 m deep and 2.5-2.7 m wide as one more
# (scenarios/runs/planner_free_masked_edge_depth.yaml; tried, not kept).
name: planner_free_edge_depth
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
  - name: bay_narrow_shallow
    scenario: bay.yaml
    set: {lot: {walls: false}, slots: {aisle_offset_m: [-2.5, 0], length_m: [4.7, 5.0], width_m: [2.5, 2.7]}}
    target_success: 0.97
