# The paper's SAC ("OFF-POM") settings, from its ML-Agents file (docs/rarlap/paper.md):
# learning rate 1e-3 constant, batch 512, buffer 100,000, 10,024 initial
# random steps, tau 0.08, 5 env steps per update, initial entropy
# coefficient 0.8 (auto-tuned), observation normalisation, 2 x 128, gamma 0.99.
sac:
  learning_rate: 1.0e-3
  batch_size: 512
  buffer_size: 100000
  learning_starts: 10024
  tau: 0.08
  steps_per_update: 5
  init_alpha: 0.8
  autotune_alpha: true
  gamma: 0.99
  hidden_units: 128
  hidden_layers: 2
  normalize_observations: true
  reward_scale: 1.0
