# parkrl's SAC defaults for `full` mode: CleanRL's recipe (docs/peers.md) with one
# gradient step per 16 env steps (one per VecEnv step of 16 envs) to keep
# up with the environment on 2 cores.
sac:
  learning_rate: 3.0e-4
  batch_size: 256
  buffer_size: 300000
  learning_starts: 10000
  tau: 0.005
  steps_per_update: 4
  init_alpha: 0.2
  autotune_alpha: true
  gamma: 0.99
  hidden_units: 128
  hidden_layers: 2
  normalize_observations: true
  reward_scale: 0.1
