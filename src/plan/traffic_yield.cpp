#include "plan/traffic_yield.h"

#include <algorithm>
#include <cmath>

namespace parkrl {

namespace {

OrientedBox predicted(const MovingObstacle& o, double t_s) {
  OrientedBox b = o.box;
  b.centre_m += t_s * o.velocity_m_s;
  return b;
}

// Some obstacle comes within the clearance of the footprint at time t_s.
bool conflict(const OrientedBox& car, const std::vector<MovingObstacle>& obstacles, double t_s, double clearance_m) {
  return std::any_of(obstacles.begin(), obstacles.end(), [&](const MovingObstacle& o) {
    return box_distance_m(car, predicted(o, t_s)) < clearance_m;
  });
}

}  // namespace

bool must_yield(const FootprintAlong& footprint_along, double speed_m_s, const std::vector<MovingObstacle>& obstacles,
                const TrafficYieldConfig& c) {
  if (obstacles.empty()) return false;
  const double v = std::max(std::abs(speed_m_s), c.min_speed_m_s);
  const OrientedBox standing = footprint_along(0.0);
  const int samples = static_cast<int>(std::ceil(c.horizon_s / c.sample_s));
  bool driving_meets = false;
  for (int k = 0; k <= samples && !driving_meets; ++k) {
    const double t = k * c.sample_s;
    driving_meets = conflict(footprint_along(v * t), obstacles, t, c.clearance_m);
  }
  if (!driving_meets) return false;
  // Waiting helps only when the car is safe where it stands.
  for (int k = 0; k <= samples; ++k) {
    if (conflict(standing, obstacles, k * c.sample_s, c.clearance_m)) return false;
  }
  return true;
}

}  // namespace parkrl
