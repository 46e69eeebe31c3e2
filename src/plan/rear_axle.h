// The rear axle's pose from the body centre's, and back. The planner and the
// tracker work on the rear axle (the point that moves on the turning
// circle); the simulator and the scenario speak of the body centre. The
// wheelbase is centred on the body (scenario/vehicle_params.h). Pure.
#pragma once

#include <cmath>

#include "core/geometry.h"

namespace parkrl {

inline Pose2 rear_axle_pose(const Pose2& centre, double wheelbase_m) {
  const double h = 0.5 * wheelbase_m;
  return {centre.x_m - h * std::cos(centre.heading_rad), centre.y_m - h * std::sin(centre.heading_rad), centre.heading_rad};
}

inline Pose2 body_centre_pose(const Pose2& rear, double wheelbase_m) {
  const double h = 0.5 * wheelbase_m;
  return {rear.x_m + h * std::cos(rear.heading_rad), rear.y_m + h * std::sin(rear.heading_rad), rear.heading_rad};
}

}  // namespace parkrl
