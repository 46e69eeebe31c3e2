# The planner-free parker's levels (scenarios/runs/planner_free_masked_parallel_open_path.yaml):
# those of curriculum_planner_free_parallel_open.yaml, and the curbless
# streets from starts on the planner's path too, as the parallel tiers were
# first learnt. Sampled, 0.15 of the episodes to the level furthest below
# its target over its last 250 episodes.
name: planner_free_parallel_open_path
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
  - name: parallel_open
    scenario: parallel_normal.yaml
    set: {lot: {curbs: false}, direction: either}
    target_success: 0.95
  - name: parallel_complex_open
    scenario: parallel_complex.yaml
    set: {lot: {curbs: false}}
    target_success: 0.90
  - name: parallel_open_path
    scenario: parallel_normal.yaml
    set: {lot: {curbs: false}, direction: either, start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.97
  - name: parallel_complex_open_path
    scenario: parallel_complex.yaml
    set: {lot: {curbs: false}, start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.95
