# The learned parker from the aisle lane (docs/learned_parker.md): the
# `guided` observation (ego, plus the planner's route ahead of the car),
# imitation of the route's tracker on every tier (behaviour cloning, then
# DAgger), then 253,952 steps of PPO with the pose reward over the tiers
# sampled as HOPE does, which teach the policy to park faster than the
# planner it imitated (its time cost). This run made the shipped checkpoint
# models/guided_parker. The PPO settings are written out here, not taken
# from a hyperparameter file, so that a checkpoint of this run evaluates
# anywhere.
name: guided
algo: ppo
curriculum: ../curriculum_guided.yaml
env:
  control: full
  observation: guided
  reward: pose
  max_steps: 600
imitation:
  demo_episodes: 400
  epochs: 30
  dagger_rounds: 6
  dagger_episodes: 200
  dagger_epochs: 10
  first_round_beta: 0.5
  learning_rate: 1.0e-3
  log_std_after: -2.0
ppo:  # full_ppo.yaml's recipe, gentler for fine-tuning a cloned policy: learning rate 1e-4, clip 0.1; 2 x 256 units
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
total_steps: 253952
checkpoint_every_steps: 49152
log_every_steps: 4096
