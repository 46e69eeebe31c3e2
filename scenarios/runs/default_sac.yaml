# SAC over the full-mode curriculum (parkrl's SAC defaults).
name: default_sac
algo: sac
hyperparameters: ../../trainer/configs/full_sac.yaml
curriculum: ../curriculum_full.yaml
env:
  control: full
  observation: ego
  reward: pose
  max_steps: 300
envs: 16
threads: 2
seed: 1
total_steps: 2000000
checkpoint_every_steps: 250000
log_every_steps: 20480
