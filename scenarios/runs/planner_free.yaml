# The planner-free parker's imitation on one tier (docs/planner_free_parker.md):
# it sees what a car could have - the `slot` observation (the ego layout, the
# target slot's corners from the map, the pose it last stood still at) over a
# 120-ray lidar - and calls no planner when it drives. The standstill teacher
# labels: Hybrid A* plans afresh from wherever the car stands, and the tracker
# drives that plan until the car stands again. Behaviour cloning on the
# teacher's episodes, then two DAgger rounds on the learner's own; episodes
# over 4 lanes on both cores. PPO's single update with a tiny learning rate
# only writes the checkpoint: the measured policy is the imitated one.
# Measured: it does not park yet (2 % on bay_normal); PPO from a larger clone
# does (scenarios/runs/planner_free_ppo.yaml, models/planner_free).
name: planner_free
algo: ppo
scenario: ../bay_normal.yaml
env: {control: full, observation: slot, sensor: lidar120, reward: pose, max_steps: 600}
imitation:
  teacher: standstill
  lanes: 4
  demo_episodes: 100
  epochs: 30
  dagger_rounds: 2
  dagger_episodes: 100
  dagger_epochs: 10
  first_round_beta: 0.5
  learning_rate: 1.0e-3
  log_std_after: -2.0
ppo: {buffer_size: 4096, minibatch_size: 512, epochs: 1, learning_rate: 1.0e-6, hidden_units: 256, hidden_layers: 2,
      activation: tanh, normalize_observations: true, init_log_std: -0.5}
envs: 16
threads: 2
seed: 1
total_steps: 4096
log_every_steps: 4096
