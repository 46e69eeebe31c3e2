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
  # position slot (the paper's is Unity's constant height). PPO, 3 seeds x
  # 200 episodes: 30.5 % with it, 25.7 % without (the difference's 95 %
  # interval -0.3 to 9.7 points; README, docs/rarlap/table.md).
  rarlap_observe_heading: true
envs: 16
threads: 2
seed: 1
total_steps: 2000000
checkpoint_every_steps: 250000
log_every_steps: 20480
