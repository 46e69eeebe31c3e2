# The planner-free parker's bay tiers with parallel_normal taught backwards along the
# planner's path (scenarios/runs/planner_free_masked_parallel_path.yaml): the
# parallel_normal lot with the car started on Hybrid A*'s path from a lane start, a
# share of 0.05-1 of the path still to drive (start.mode path: only the
# start is planned, never a decision), beside the lane starts the tier is
# measured from. Sampled, 0.3 of the episodes to the level furthest below
# its target over its last 250 episodes.
name: planner_free_parallel_path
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
  - name: parallel_normal_path
    scenario: parallel_normal.yaml
    set: {start: {mode: path, path_remaining: [0.05, 1]}}
    target_success: 0.97
  - name: parallel_normal
    scenario: parallel_normal.yaml
    target_success: 0.97
