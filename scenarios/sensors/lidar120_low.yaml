# The lidar120 ring (120 rays over 360 deg, the first straight ahead, 10 m)
# mounted at 0.1 m, below the 0.15 m curbs, so that its rays and the action
# mask see them (docs/planner_free_parker.md, "New levels").
name: lidar120_low
max_range_m: 10
mount_height_m: 0.1
noise_std_m: 0
dropout: 0
ring: {count: 120}
