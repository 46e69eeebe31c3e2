# parkrl's PPO defaults for `full` mode (steering and signed speed), CleanRL's
# continuous-control recipe (docs/peers.md) at parkrl's scale: 4096 steps per
# update (256 per env with 16 envs), 8 epochs of 512-sample minibatches,
# learning rate 3e-4 annealed, GAE 0.95, clip 0.2, rewards scaled by the std
# of the discounted return, global gradient clip 0.5, initial std 0.6.
ppo:
  buffer_size: 4096
  minibatch_size: 512
  epochs: 8
  learning_rate: 3.0e-4
  learning_rate_schedule: linear
  entropy_coef: 0.0
  clip: 0.2
  clip_schedule: constant
  gae_lambda: 0.95
  gamma: 0.99
  hidden_units: 128
  hidden_layers: 2
  activation: tanh
  normalize_observations: true
  scale_rewards: true
  clip_value: false
  max_grad_norm: 0.5
  init_log_std: -0.5
  adam_eps: 1.0e-5
