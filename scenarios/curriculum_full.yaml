# The full-mode curriculum (ML-Agents-style lessons, peers.md): from an empty
# bay lot with a long run-up to busy lots with tight slots and short run-ups,
# across the bay, angled and parallel templates. A lesson ends when its
# smoothed success rate (strict parked criterion) passes the threshold after
# at least min_episodes of its own episodes; every change is logged with its
# reason in RUN/curriculum.log.
name: full
mode: sequential
lessons:
  - name: bay_empty
    scenario: bay_easy.yaml
    completion: {measure: success_rate, threshold: 0.7, min_episodes: 300, smoothing: 0.98}
  - name: bay_sparse
    scenario: bay_easy.yaml
    set: {occupancy: {probability: 0.25}, start: {distance_m: [10, 16]}}
    completion: {measure: success_rate, threshold: 0.6, min_episodes: 300, smoothing: 0.98}
  - name: bay_half
    scenario: bay.yaml
    set: {start: {distance_m: [8, 14]}}
    completion: {measure: success_rate, threshold: 0.5, min_episodes: 300, smoothing: 0.98}
  - name: angled_half
    scenario: angled.yaml
    completion: {measure: success_rate, threshold: 0.5, min_episodes: 300, smoothing: 0.98}
  - name: parallel_sparse
    scenario: parallel.yaml
    set: {occupancy: {probability: 0.3}, direction: either}
    completion: {measure: success_rate, threshold: 0.4, min_episodes: 300, smoothing: 0.98}
  - name: bay_normal
    scenario: bay_normal.yaml
    completion: {measure: success_rate, threshold: 0.4, min_episodes: 300, smoothing: 0.98}
  - name: bay_complex
    scenario: bay_complex.yaml
