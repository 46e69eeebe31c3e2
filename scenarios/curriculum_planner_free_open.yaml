# The planner-free parker's levels (scenarios/runs/planner_free_masked_open.yaml):
# the bay tiers and angled, with angled also started on the planner's path,
# and the bay lot without its walls (lot.walls: false), so that the bays
# are open at the back and the car must stop by the slot, not by the wall
# that the action mask brakes for. Sampled, 0.3 of the episodes to the
# level furthest below its target over its last 250 episodes.
name: planner_free_open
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
