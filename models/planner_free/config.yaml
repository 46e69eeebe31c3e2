# The planner-free parker on one tier, imitation then PPO
# (docs/planner_free_parker.md, "PPO from the clone"): the `slot`
# observation over a 120-ray lidar, no planner when it drives. Behaviour
# cloning of 1,000 standstill-teacher episodes (no DAgger: its rounds made
# the clone worse), then PPO with the pose reward (its time cost included)
# on bay_normal from the aisle lane, with the guided parker's fine-tuning
# recipe: learning rate 1e-4 decaying linearly, clip 0.1, exploration noise
# e^-2 after cloning, the critic trained alone for the first 49,152 steps.
name: planner_free_ppo
algo: ppo
scenario: ../bay_normal.yaml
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
total_steps: 4014080
checkpoint_every_steps: 491520
log_every_steps: 40960
