# The masked planner-free parker on from models/planner_free_masked_open_longer
# with the parallel slots (docs/planner_free_parker.md, "A tighter margin at
# the slot"): the mask keeps 0.03 m instead of 0.1 m within 1.5 m of the
# target slot, as the planner keeps its slot margin there; parallel_normal
# joins the levels, from the lane and started on the planner's path.
name: planner_free_masked_parallel_slot
algo: ppo
curriculum: ../curriculum_planner_free_parallel_slot.yaml
init_from: ../../models/planner_free_masked_open_longer
init_from_log_std: -0.5
env:
  control: full
  observation: slot
  sensor: lidar120_low
  reward: pose
  max_steps: 600
  action_mask: {enabled: true, redirect: true, slot_margin_m: 0.03}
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
