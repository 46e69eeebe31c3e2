# The paper's PPO ("ON-POM") settings, from its ML-Agents file (docs/rarlap/paper.md):
# batch 512, buffer 1024, learning rate 1e-3 constant, entropy beta 0.005,
# clip epsilon 0.3 (linear schedule), GAE lambda 0.99, 3 epochs, observation
# normalisation, 2 x 128 hidden units, gamma 0.99, time horizon 64. With 16
# environments a buffer of 1024 steps is 64 steps each: the time horizon.
#
# Below the line: how ML-Agents' PPO computes with them, the keys where
# parkrl's own PPO (trainer/configs/full_ppo.yaml) differs
# (docs/rarlap/mlagents_fidelity.md; the ablation there measures each).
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
  normalize_observations: true
  # ---- ML-Agents' implementation ----
  clip_end: 0.1                # epsilon decays linearly to 0.1, not 0
  activation: swish
  init: mlagents               # Kaiming-normal layers, mean head gain 0.2, Xavier value head
  init_log_std: 0.0            # log sigma a free parameter starting at 0
  action_clip: 3.0             # the car receives clamp(a, -3, 3) / 3
  advantage_normalization: buffer
  entropy_over_actions: mean
  value_coef: 1.0              # ML-Agents' 0.5 x mean((R - V)^2); parkrl's loss has its own 1/2
  clip_value: true             # clipped around the old value by epsilon, in the raw return scale
  scale_rewards: false         # rewards are not scaled
  observation_clip: 5.0        # the normaliser clips at +-5 standard deviations
  max_grad_norm: 0             # no gradient clipping
  adam_eps: 1.0e-8             # PyTorch's Adam default
