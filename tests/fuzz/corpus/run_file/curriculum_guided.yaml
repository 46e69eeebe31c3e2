# The guided parker's levels (scenarios/runs/guided.yaml): every tier of the
# tiers table from the aisle lane, sampled as HOPE does (docs/learned_parker.md).
# Imitation draws its episodes evenly from all of them; PPO then gives half
# its episodes to the level furthest below its target over its last 250.
name: guided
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
  - name: angled
    scenario: angled.yaml
    target_success: 0.97
  - name: parallel_normal
    scenario: parallel_normal.yaml
    target_success: 0.97
  - name: parallel_complex
    scenario: parallel_complex.yaml
    target_success: 0.93
  - name: parallel_extreme
    scenario: parallel_extreme.yaml
    target_success: 0.85
