# The paper's experiment: PPO with its ML-Agents settings as ML-Agents
# computes them (trainer/configs/rarlap_ppo.yaml), the MAR reward,
# steering-only control at constant speed, in the paper's scene. 5 seeds x
# 200 episodes: 79.6 % (docs/rarlap/table.md); rarlap_ppo_unclipped.yaml is
# the same without ML-Agents' value clipping, and
# rarlap_ppo_unclipped_clamped.yaml also with clamp(a, -1, 1) (91.3 %, 10 seeds).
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
  # position slot (the paper's is Unity's constant height). With CleanRL's
  # PPO computation, 3 seeds x 200 episodes: 30.5 % with it, 25.7 % without
  # (the difference's 95 % interval -0.3 to 9.7 points; README).
  rarlap_observe_heading: true
envs: 16
threads: 2
seed: 1
total_steps: 2000000
checkpoint_every_steps: 250000
log_every_steps: 20480
