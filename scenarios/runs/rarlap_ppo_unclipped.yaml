# The paper's PPO as ML-Agents computes it (rarlap_ppo.yaml) with one change:
# the value loss is not clipped around the old values. ML-Agents clips the
# value's change at epsilon (0.3, decaying to 0.1) in the raw return scale,
# where the returns are about 3000: the critic can hardly move, and 1 seed in
# 5 collapses. Unclipped, PPO-MAR parks 90.0 % on seeds 1-5 (200 episodes
# each, every seed 84 % or more) but 81.7 % on seeds 1-10, where seed 8
# collapses into timeouts (docs/rarlap/mlagents_fidelity.md,
# tools/ablate_mlagents.sh --seeds 10 --variants no_value_clip).
# rarlap_ppo_unclipped_clamped.yaml adds clamp(a, -1, 1): 91.3 % on 10 seeds.
name: rarlap_ppo_unclipped
algo: ppo
hyperparameters: ../../trainer/configs/rarlap_ppo.yaml
scenario: ../rarlap.yaml
env:
  control: rarlap
  observation: rarlap
  reward: mar
  max_steps: 400
  ray_collision_m: 0.2
  rarlap_observe_heading: true
ppo:
  clip_value: false
envs: 16
threads: 2
seed: 1
total_steps: 2000000
checkpoint_every_steps: 250000
log_every_steps: 20480
