# The planner-free parker over the bay tiers (docs/planner_free_parker.md,
# "Over the tiers"): PPO continues from the one-tier parker
# (models/planner_free, made by planner_free_ppo.yaml) over
# scenarios/curriculum_planner_free.yaml, with the same observation and
# reward and the PPO recipe at half its learning rate (5e-5, decaying
# linearly), so that it keeps what it parks; the critic alone learns the
# new levels' values for the first 49,152 steps. No planner when it drives.
name: planner_free_tiers
algo: ppo
curriculum: ../curriculum_planner_free.yaml
init_from: ../../models/planner_free
env: {control: full, observation: slot, sensor: lidar120, reward: pose, max_steps: 600}
imitation:
  critic_warmup_steps: 49152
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
total_steps: 6553600
checkpoint_every_steps: 491520
log_every_steps: 40960
