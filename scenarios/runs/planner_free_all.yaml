# The planner-free parker over every bay tier and the angled lot from the
# start (docs/planner_free_parker.md, "All levels from the start"): the
# one-tier recipe of planner_free_ppo.yaml (the `slot` observation over a
# 120-ray lidar; behaviour cloning of 1,000 standstill-teacher episodes,
# here drawn from every level; then PPO with the pose reward) over
# scenarios/curriculum_planner_free_all.yaml. No planner when it drives.
name: planner_free_all
algo: ppo
curriculum: ../curriculum_planner_free_all.yaml
env: {control: full, observation: slot, sensor: lidar120, reward: pose, max_steps: 600}
imitation:
  teacher: standstill
  lanes: 4
  demo_episodes: 1000
  epochs: 30
  dagger_rounds: 0
  learning_rate: 1.0e-3
  log_std_after: -2.0
  critic_warmup_steps: 49152
ppo:
  buffer_size: 4096
  minibatch_size: 512
  epochs: 8
  learning_rate: 1.0e-4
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
