# PPO in full mode (steering and signed speed, the pose reward) over the
# full-mode levels sampled as HOPE does (scenarios/curriculum_full_sampled.yaml).
name: default_sampled
algo: ppo
hyperparameters: ../../trainer/configs/full_ppo.yaml
curriculum: ../curriculum_full_sampled.yaml
env:
  control: full
  observation: ego
  reward: pose
  max_steps: 300
envs: 16
threads: 2
seed: 1
total_steps: 16000000
checkpoint_every_steps: 1000000
log_every_steps: 81920
