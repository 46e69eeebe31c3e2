# The shipped parker (models/planner_free_masked_edge_half) trained on
# with moving traffic as two more levels (bay_traffic, parallel_traffic)
# and the rays' velocities in its observation (env.ray_velocities; the
# warm start gives them zero weights, trainer/widen_inputs.h), otherwise
# as it was trained (docs/planner_free_parker.md, "With moving traffic").
name: planner_free_masked_velocities
algo: ppo
curriculum: ../curriculum_planner_free_edge_traffic.yaml
init_from: ../../models/planner_free_masked_edge_half
init_from_log_std: -0.5
env:
  control: full
  observation: slot
  sensor: lidar120_low
  reward: pose
  map_slot_edge: true
  ray_velocities: true
  max_steps: 600
  action_mask: {enabled: true, redirect: true, slot_margin_m: 0.03, slot_margin_parallel_only: true}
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
total_steps: 2007040
checkpoint_every_steps: 491520
log_every_steps: 40960
