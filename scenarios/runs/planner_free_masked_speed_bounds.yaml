# planner_free_masked_edge_half.yaml trained on from the shipped checkpoint
# with the action mask that it is evaluated with (docs/planner_free_parker.md,
# "The mask at evaluation"): a margin of 0.03 m plus 0.03 m per m/s of
# speed, 0.03 m plus 0.04 m per m/s near a parallel slot, and the lot's
# bounds for the mask alone; for half as many steps. Measured and not
# kept: the shipped checkpoint with that mask at evaluation does better.
name: planner_free_masked_speed_bounds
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
  max_steps: 600
  action_mask: {enabled: true, redirect: true, margin_m: 0.03, speed_margin_s: 0.03, slot_margin_m: 0.03,
                slot_margin_parallel_only: true, lot_bounds: true,
                slot_speed_margin_s: 0.04}
imitation:
  critic_warmup_steps: 49152
ppo:
  buffer_size: 4096
  minibatch_size: 512
  epochs: 8
  learning_rate: 3.0e-5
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
total_steps: 1003520
checkpoint_every_steps: 491520
log_every_steps: 40960
