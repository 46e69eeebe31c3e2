# The paper's 10 rays (docs/rarlap/paper.md): 4 front and 4 rear rays 25 deg apart, one
# per side at 65 deg from the outermost front ray, 8 m. Angles are
# counter-clockwise from the car's nose; rays start at the body centre.
name: rarlap
max_range_m: 8
mount_height_m: 0.5
noise_std_m: 0
dropout: 0
rays:
  - {angle_deg: -37.5}
  - {angle_deg: -12.5}
  - {angle_deg: 12.5}
  - {angle_deg: 37.5}
  - {angle_deg: 142.5}
  - {angle_deg: 167.5}
  - {angle_deg: 192.5}
  - {angle_deg: 217.5}
  - {angle_deg: 102.5}
  - {angle_deg: -102.5}
