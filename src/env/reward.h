// The rewards: the paper's GOR, DPR and MAR (docs/rarlap/paper.md) and parkrl's pose
// reward for real parking. Pure functions of a hand-buildable input, so each
// value is testable. Thread-safe.
#pragma once

#include "env/env_config.h"

namespace parkrl {

struct RewardInput {
  bool success = false;    // the mode's success: trigger (rarlap) or parked (full)
  bool crashed = false;    // collision or out of bounds
  double distance_m = 0.0; // body centre to slot centre, after the step
  bool milestone_reached = false;
  // pose: the shaping potential before and after the step.
  double potential_before = 0.0;
  double potential_after = 0.0;
  bool standing = false;   // the car stands after the step (pose: the standing cost)
};

double reward(RewardKind kind, const RewardConfig& c, const RewardInput& in);

// phi = -distance - heading weight * |heading error| + inside weight * inside fraction
//       - speed weight * |speed| * inside fraction.
double pose_potential(const RewardConfig& c, double distance_m, double heading_error_rad, double inside_fraction,
                      double speed_m_s = 0.0);

}  // namespace parkrl
