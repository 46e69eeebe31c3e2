# A 120-ray lidar ring over 360 deg, the first ray straight ahead, 10 m like
# HOPE's lidar (docs/peers.md), at bumper height.
name: lidar120
max_range_m: 10
mount_height_m: 0.5
noise_std_m: 0
dropout: 0
ring: {count: 120}
