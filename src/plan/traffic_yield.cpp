#include "plan/traffic_yield.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkrl {

namespace {

OrientedBox predicted(const MovingObstacle& o, double t_s) {
  OrientedBox b = o.box;
  b.centre_m += t_s * o.velocity_m_s;
  return b;
}

}  // namespace

double first_conflict_s(const FootprintAt& car_at, const std::vector<MovingObstacle>& obstacles,
                        double horizon_s, double sample_s, double clearance_m) {
  const int samples = static_cast<int>(std::ceil(horizon_s / sample_s));
  for (int k = 0; k <= samples; ++k) {
    const double t = k * sample_s;
    const OrientedBox car = car_at(t);
    for (const MovingObstacle& o : obstacles) {
      if (box_distance_m(car, predicted(o, t)) < clearance_m) return t;
    }
  }
  return std::numeric_limits<double>::infinity();
}

double route_distance_m(double t_s, double speed_m_s, const std::vector<double>& segments_m, double cusp_pause_s) {
  double distance_m = 0.0;
  double left_s = t_s;
  for (size_t i = 0; i < segments_m.size(); ++i) {
    if (i > 0) left_s -= cusp_pause_s;
    if (left_s <= 0.0) break;
    const double driven_m = std::min(segments_m[i], left_s * speed_m_s);
    distance_m += driven_m;
    left_s -= driven_m / speed_m_s;
    if (driven_m < segments_m[i]) break;
  }
  return distance_m;
}

YieldAdvice advise_yield_at(const FootprintAt& driving_at, const OrientedBox& standing,
                            const std::vector<MovingObstacle>& obstacles, const TrafficYieldConfig& c) {
  if (obstacles.empty()) return YieldAdvice::kDriveOn;
  const double driving_meets_s = first_conflict_s(driving_at, obstacles, c.horizon_s, c.sample_s, c.clearance_m);
  if (!std::isfinite(driving_meets_s)) return YieldAdvice::kDriveOn;
  const double standing_meets_s = first_conflict_s([&](double) { return standing; }, obstacles,
                                                   c.standing_horizon_s, c.sample_s, c.clearance_m);
  return std::isfinite(standing_meets_s) ? YieldAdvice::kEvade : YieldAdvice::kWait;
}

YieldAdvice advise_yield(const FootprintAlong& footprint_along, double speed_m_s,
                         const std::vector<MovingObstacle>& obstacles, const TrafficYieldConfig& c) {
  const double v = std::max(std::abs(speed_m_s), c.min_speed_m_s);
  return advise_yield_at([&](double t) { return footprint_along(v * t); }, footprint_along(0.0), obstacles, c);
}

bool must_yield(const FootprintAlong& footprint_along, double speed_m_s, const std::vector<MovingObstacle>& obstacles,
                const TrafficYieldConfig& c) {
  return advise_yield(footprint_along, speed_m_s, obstacles, c) == YieldAdvice::kWait;
}

}  // namespace parkrl
