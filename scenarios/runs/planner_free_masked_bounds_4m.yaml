# planner_free_masked_bounds.yaml at the learning rate and for the steps
# of the stage that brought in the slot's edge
# (planner_free_masked_edge.yaml: 5e-5, 4M steps; docs/planner_free_parker.md,
# "The lot's bounds drawn").
name: planner_free_masked_bounds_4m
algo: ppo
curriculum: ../curriculum_planner_free_edge_half.yaml
init_from: ../../models/planner_free_masked_edge_half
init_from_log_std: -0.5
env:
  control: full
  observation: slot
  sensor: lidar120_low
  reward: pose
  map_slot_edge: true
  map_lot_bounds: true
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
total_steps: 4014080
checkpoint_every_steps: 491520
log_every_steps: 40960
