# The planner-free parker's levels when it learns them all from the start
# (scenarios/runs/planner_free_all.yaml): the bay tiers and the angled lot,
# from the aisle lane. Cloning draws its demonstrations from every level
# alike; PPO then samples as HOPE does, a smaller share (0.3) going to the
# level furthest below its target, so that a level still at 0 cannot take
# half the data (docs/planner_free_parker.md, "Over the tiers").
name: planner_free_all
mode: sampled
warmup_episodes: 300
focus_share: 0.3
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
