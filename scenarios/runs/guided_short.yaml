# A short guided run for tools/run.sh, to see learning happen in about two
# minutes: scenarios/runs/guided.yaml with fewer imitation episodes and a
# short PPO phase. The shipped checkpoint (models/guided_parker) is the full run.
name: guided_short
algo: ppo
curriculum: ../curriculum_guided.yaml
env:
  control: full
  observation: guided
  reward: pose
  max_steps: 600
imitation:
  demo_episodes: 60
  epochs: 30
  dagger_rounds: 4
  dagger_episodes: 40
  dagger_epochs: 10
  first_round_beta: 0.5
  learning_rate: 1.0e-3
  log_std_after: -2.0
ppo:  # as scenarios/runs/guided.yaml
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
total_steps: 20480
checkpoint_every_steps: 20480
log_every_steps: 4096
