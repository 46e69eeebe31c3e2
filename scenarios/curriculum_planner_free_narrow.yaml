# The planner-free parker's levels with narrower aisles
# (scenarios/runs/planner_free_masked_narrow.yaml): the levels of
# curriculum_planner_free_open.yaml, and the bay lot without its walls with
# both rows of bays moved up to 2.5 m towards the lanes (slots.aisle_offset_m),
# so that 7-11.5 m lie between the rows instead of 11.5 m: less room to swing
# in. Sampled, 0.3 of the episodes to the level furthest below its target
# over its last 250 episodes.
name: planner_free_narrow
mode: sampled
warmup_episodes: 300
focus_share: 0.3
window_episodes: 250
lessons:
  - name: bay
    scenario: bay.yaml
    target_success: 0.97
  - name: bay_normal
    scenario: bay_normal.yaml
    target_success: 0.97
  - name: bay_complex
    scenario: bay_complex.yaml
    target_success: 0.93
  - name: angled_path
    scenario: angled.yaml
    set: {start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.97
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
