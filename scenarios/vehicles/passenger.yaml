# Vehicle preset 'passenger': a typical passenger car, 4.6 x 1.9 m, wheelbase 2.75 m (docs/peers.md).
# Copy and edit for another car: 'preset: passenger' as the first key keeps the
# fields you leave out. Units are in the key names.
name: passenger
length_m: 4.6
width_m: 1.9
height_m: 1.5
ground_clearance_m: 0.15
chassis_mass_kg: 1400
com_height_m: 0.55
wheelbase_m: 2.75
track_m: 1.6
wheel_radius_m: 0.32
wheel_mass_kg: 25
tyre_friction: 1
suspension_stiffness_n_m: 60000
suspension_damping_n_s_m: 4000
max_steer_rad: 0.61
steer_rate_rad_s: 1
drive: rear
max_speed_m_s: 5
max_reverse_speed_m_s: 2.5
max_drive_torque_n_m: 1200
max_brake_torque_n_m: 2500
rolling_torque_n_m: 5
