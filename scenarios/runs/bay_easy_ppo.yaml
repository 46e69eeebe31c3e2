# full mode on the easy bay lessons alone: the quickest check that the pose
# reward teaches parking (stop inside the slot, aligned).
name: bay_easy_ppo
algo: ppo
hyperparameters: ../../trainer/configs/full_ppo.yaml
scenario: ../bay_easy.yaml
env:
  control: full
  observation: ego
  reward: pose
  max_steps: 300
envs: 16
threads: 2
seed: 1
total_steps: 3000000
checkpoint_every_steps: 500000
log_every_steps: 40960
