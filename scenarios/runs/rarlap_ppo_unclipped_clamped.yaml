# The paper's PPO as ML-Agents computes it (rarlap_ppo.yaml) with two of
# parkrl's own choices, the two that each collapsed no seed of 5 in the
# ablation (docs/rarlap/mlagents_fidelity.md):
# - the value loss is not clipped around the old values (ML-Agents clips the
#   value's change at epsilon in the raw return scale, where the returns are
#   about 3000, so the critic can hardly move);
# - the car receives clamp(a, -1, 1), not ML-Agents' clamp(a, -3, 3) / 3.
# PPO-MAR, 200 sampled episodes per seed: seeds 1-5 93.4 % success, 6.6 %
# collisions; seeds 1-10 91.3 % and 8.7 %, every seed 80 % or more
# (tools/ablate_mlagents.sh --seeds 10 --variants unclipped_action_clip).
name: rarlap_ppo_unclipped_clamped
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
  action_clip: 1
envs: 16
threads: 2
seed: 1
total_steps: 2000000
checkpoint_every_steps: 250000
log_every_steps: 20480
