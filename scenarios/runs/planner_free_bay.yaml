# The one-tier planner-free parker trained twice as long
# (docs/planner_free_parker.md, "Twice as long on one tier"): PPO continues
# from models/planner_free (made by planner_free_ppo.yaml) on bay_normal,
# the same observation and reward, at half the first run's learning rate
# (5e-5, decaying linearly) for another 4,014,080 steps: the first run's
# second half was where the final approach was learnt. No planner when it
# drives.
name: planner_free_bay
algo: ppo
scenario: ../bay.yaml
init_from: ../../models/planner_free_longer
env: {control: full, observation: slot, sensor: lidar120, reward: pose, max_steps: 600}
ppo:
  buffer_size: 4096
  minibatch_size: 512
  epochs: 8
  learning_rate: 5.0e-5
  learning_rate_schedule: linear
  entropy_coef: 0.0
  clip: 0.1
  clip_schedule: constant
  gae_lambda: 0.95
  gamma: 0.99
  hidden_units: 256
  hidden_layers: 2
  activation: tanh
  normalize_observations: true
  scale_rewards: true
  clip_value: false
  max_grad_norm: 0.5
  init_log_std: -0.5
  adam_eps: 1.0e-5
envs: 16
threads: 2
seed: 1
total_steps: 4014080
checkpoint_every_steps: 491520
log_every_steps: 40960
