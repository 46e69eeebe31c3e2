# The paper's PPO ("ON-POM") settings, from its ML-Agents file (rarlap.md):
# batch 512, buffer 1024, learning rate 1e-3 constant, entropy beta 0.005,
# clip epsilon 0.3 (linear schedule), GAE lambda 0.99, 3 epochs, observation
# normalisation, 2 x 128 hidden units, gamma 0.99, time horizon 64. With 16
# environments a buffer of 1024 steps is 64 steps each: the time horizon.
# ML-Agents does not scale rewards; the value clip follows its PPO.
ppo:
  buffer_size: 1024
  minibatch_size: 512
  epochs: 3
  learning_rate: 1.0e-3
  learning_rate_schedule: constant
  entropy_coef: 0.005
  entropy_coef_schedule: constant
  clip: 0.3
  clip_schedule: linear
  gae_lambda: 0.99
  gamma: 0.99
  hidden_units: 128
  hidden_layers: 2
  activation: tanh
  normalize_observations: true
  scale_rewards: false
  clip_value: true
  max_grad_norm: 0   # ML-Agents clips no gradients; with unscaled rewards a global clip lets the critic starve the actor
  adam_eps: 1.0e-8
