# The short chain, part one of three: from models/planner_free (the PPO
# stage on bay_normal, without the mask) straight to the shipped parker's
# setting: the action mask, the map's slot edge, the low lidar and every
# level of curriculum_planner_free_edge.yaml, for 8M steps, the log std kept
# (docs/planner_free_parker.md, "A shorter chain").
name: planner_free_short_a
algo: ppo
curriculum: ../curriculum_planner_free_edge.yaml
init_from: ../../models/planner_free
env:
  control: full
  observation: slot
  sensor: lidar120_low
  reward: pose
  map_slot_edge: true
  max_steps: 600
  action_mask: {enabled: true, redirect: true, slot_margin_m: 0.03, slot_margin_parallel_only: true}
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
total_steps: 8028160
checkpoint_every_steps: 491520
log_every_steps: 40960
