# The planner-free parker's levels with the parallel slots
# (scenarios/runs/planner_free_masked_parallel_slot.yaml): the bay tiers,
# angled and the bays open at the back as before, and parallel_normal both
# from the lane and started on the planner's path (0.05-1 of it still to
# drive: a reverse curriculum; only the start is planned, never a decision).
# Sampled, 0.3 of the episodes to the level furthest below its target over
# its last 250 episodes.
name: planner_free_parallel_slot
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
  - name: angled
    scenario: angled.yaml
    target_success: 0.97
  - name: bay_open
    scenario: bay.yaml
    set: {lot: {walls: false}}
    target_success: 0.97
  - name: parallel_normal_path
    scenario: parallel_normal.yaml
    set: {start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.97
  - name: parallel_normal
    scenario: parallel_normal.yaml
    target_success: 0.95
