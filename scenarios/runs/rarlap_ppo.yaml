# The paper's experiment: PPO with its ML-Agents settings, the MAR reward,
# steering-only control at constant speed, in the paper's scene.
name: rarlap_ppo
algo: ppo
hyperparameters: ../../trainer/configs/rarlap_ppo.yaml
scenario: ../rarlap.yaml
env:
  control: rarlap
  observation: rarlap
  reward: mar
  max_steps: 400
  ray_collision_m: 0.2
  # parkrl's one change to the paper's observation: the heading in the third
  # position slot (the paper's is Unity's constant height). Without it PPO
  # reached 51 % in 2,000,000 steps (seed 1), with it 100 % (README).
  rarlap_observe_heading: true
envs: 16
threads: 2
seed: 1
total_steps: 2000000
checkpoint_every_steps: 250000
log_every_steps: 20480
