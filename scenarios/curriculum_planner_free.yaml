# The planner-free parker's levels (scenarios/runs/planner_free_tiers.yaml):
# the bay tiers of the tiers table, from the aisle lane, sampled as HOPE
# does (docs/planner_free_parker.md). Half of the episodes go to the level
# furthest below its target over its last 250 episodes. The angled lot is
# not among them: a level the policy never parks took the focus and the
# others' success fell (docs/planner_free_parker.md, "Over the tiers").
name: planner_free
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
