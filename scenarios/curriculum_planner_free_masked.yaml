# The masked planner-free parker's levels (scenarios/runs/planner_free_masked.yaml):
# the three occupied bay tiers, from the aisle lane, sampled as HOPE does,
# with 0.3 of the episodes (not half) going to the level furthest below its
# target over its last 250 episodes (docs/planner_free_parker.md).
name: planner_free_masked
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
