# The planner-free parker's levels with parallel_normal added to the bay tiers
# (scenarios/runs/planner_free_masked_parallel.yaml): sampled as in
# curriculum_planner_free.yaml, half of the episodes to the level furthest
# below its target over its last 250 episodes.
name: planner_free_parallel
mode: sampled
warmup_episodes: 300
focus_share: 0.5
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
  - name: parallel_normal
    scenario: parallel_normal.yaml
    target_success: 0.95
