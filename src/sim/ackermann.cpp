#include "sim/ackermann.h"

#include <cmath>
#include <limits>

namespace parkrl {

FrontWheelAngles ackermann_angles(double steer_rad, double wheelbase_m, double track_m) {
  // Each wheel points perpendicular to the line to the turning centre at
  // (0, R) from the rear axle centre, R = L / tan(steer): tan(wheel) =
  // L / (R -+ T/2) = L t / (L -+ (T/2) t) with t = tan(steer). One formula
  // holds for both signs; the denominators stay positive below 70 deg.
  const double t = std::tan(steer_rad);
  const double half_track_m = 0.5 * track_m;
  return {std::atan(wheelbase_m * t / (wheelbase_m - half_track_m * t)),
          std::atan(wheelbase_m * t / (wheelbase_m + half_track_m * t))};
}

double rear_axle_turn_radius_m(double steer_rad, double wheelbase_m) {
  const double t = std::tan(steer_rad);
  if (t == 0.0) return std::numeric_limits<double>::infinity();
  return wheelbase_m / std::abs(t);
}

}  // namespace parkrl
