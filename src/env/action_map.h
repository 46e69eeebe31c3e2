// Full control's action map, written once: the env turns an action into a
// command (parking_env.cpp), and the experts that drive it turn their
// commands back into actions (the route guide, the planner driver, the
// replan teacher, the shot assist, the scripted driver).
//   action[0] in [-1, 1]: the steering angle as a share of the maximum
//     (steer_input: angle);
//   action[1] in [-1, 1]: the signed speed (speed_input: speed). Within
//     +-full_stop_deadband the car is braked to a stop; beyond it the speed
//     grows linearly from 0 to full_max_speed_m_s (full_max_reverse_m_s
//     backwards) at +-1.
#pragma once

#include "env/env_config.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

// The steering angle (rad) that a steering action commands.
double full_action_steer_rad(const VehicleParams& vehicle, double steer_action);
// The signed speed (m/s) that a speed action commands.
double full_action_speed_m_s(const EnvConfig& config, double speed_action);
// Their inverse: the action that commands (steer_rad, speed_m_s), clipped
// to the action box; a speed of exactly 0 is the middle of the dead band.
void command_to_full_action(const EnvConfig& config, const VehicleParams& vehicle, double steer_rad,
                            double speed_m_s, float* action);

}  // namespace parkrl
