#include "env/action_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.h"

namespace parkrl {

namespace {

// The distance from a point (in the footprint's frame) to the footprint's
// rectangle; negative inside (the depth to the nearest side).
double clearance_to_box_m(const Vec2& q, double half_length_m, double half_width_m) {
  const double dx = std::abs(q.x()) - half_length_m;
  const double dy = std::abs(q.y()) - half_width_m;
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

// The body centre's pose (in the start's car frame) after the rear axle has
// travelled the signed arc length `d_m` at curvature `k_per_m`.
Pose2 pose_along_arc(double d_m, double k_per_m, double wheelbase_m) {
  const double theta = k_per_m * d_m;
  double x = d_m, y = 0.5 * k_per_m * d_m * d_m;  // the straight limit
  if (std::abs(k_per_m) > 1e-9) {
    x = std::sin(theta) / k_per_m;
    y = (1.0 - std::cos(theta)) / k_per_m;
  }
  const double h = 0.5 * wheelbase_m;
  return {-h + x + h * std::cos(theta), y + h * std::sin(theta), theta};
}

double min_clearance_m(const Scan& scan, const Pose2& at, double half_length_m, double half_width_m) {
  const double c = std::cos(at.heading_rad), s = std::sin(at.heading_rad);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scan.point_car_m.size(); ++i) {
    if (scan.hit_static[i] < 0) continue;
    const double px = scan.point_car_m[i].x() - at.x_m, py = scan.point_car_m[i].y() - at.y_m;
    best = std::min(best, clearance_to_box_m({c * px + s * py, -s * px + c * py}, half_length_m, half_width_m));
  }
  return best;
}

}  // namespace

double free_travel_m(const Scan& scan, const VehicleParams& vehicle, double steer_rad, double direction,
                     const ActionMaskConfig& mask) {
  const double half_length = 0.5 * vehicle.length_m, half_width = 0.5 * vehicle.width_m;
  const double k = std::tan(std::clamp(steer_rad, -vehicle.max_steer_rad, vehicle.max_steer_rad)) / vehicle.wheelbase_m;
  const double sign = direction >= 0.0 ? 1.0 : -1.0;
  const double start = min_clearance_m(scan, {0.0, 0.0, 0.0}, half_length, half_width);
  const double floor = std::min(mask.margin_m, start - 1e-3);
  const int samples = static_cast<int>(std::ceil(mask.horizon_m / mask.step_m));
  for (int i = 1; i <= samples; ++i) {
    const double d = std::min(i * mask.step_m, mask.horizon_m);
    if (min_clearance_m(scan, pose_along_arc(sign * d, k, vehicle.wheelbase_m), half_length, half_width) < floor)
      return (i - 1) * mask.step_m;
  }
  return mask.horizon_m;
}

namespace {

// The free travel of an arc for a command in `direction`, looked at as far
// as `needed_m`: the commanded angle's arc and the actuator's current one's.
double arc_travel_m(const Scan& scan, const VehicleParams& vehicle, const ActionMaskConfig& mask, double current_steer_rad,
                    double steer_rad, double direction, double needed_m) {
  ActionMaskConfig needed = mask;
  needed.horizon_m = std::min(mask.horizon_m, needed_m);
  double free = free_travel_m(scan, vehicle, steer_rad, direction, needed);
  if (free > 0.0 && steer_rad != current_steer_rad)
    free = std::min(free, free_travel_m(scan, vehicle, current_steer_rad, direction, needed));
  return free;
}

// The speed the car can brake from within `free_m`, this decision's travel
// at about its current speed taken off first.
double speed_cap_m_s(const ActionMaskConfig& mask, double free_m, double current_speed_m_s, double period_s) {
  const double room = std::max(0.0, free_m - std::abs(current_speed_m_s) * period_s);
  const double cap = std::sqrt(2.0 * mask.brake_m_s2 * room);
  return cap < 0.05 ? 0.0 : cap;
}

}  // namespace

MaskedCommand masked_command(const Scan& scan, const VehicleParams& vehicle, const ActionMaskConfig& mask,
                             double current_steer_rad, double current_speed_m_s, double steer_rad, double speed_m_s,
                             double period_s) {
  MaskedCommand out{steer_rad, 0.0, false};
  if (speed_m_s == 0.0) return out;
  const double direction = speed_m_s > 0.0 ? 1.0 : -1.0;
  const double drift_m = std::abs(current_speed_m_s) * period_s;
  // Only the travel that the commanded speed needs is looked at.
  const double needed_m = speed_m_s * speed_m_s / (2.0 * mask.brake_m_s2) + drift_m + mask.step_m;
  const double free = arc_travel_m(scan, vehicle, mask, current_steer_rad, steer_rad, direction,
                                   mask.redirect ? std::max(needed_m, mask.min_travel_m + mask.step_m) : needed_m);
  if (!mask.redirect || free >= std::min(needed_m, mask.min_travel_m)) {
    out.speed_m_s = direction * std::min(std::abs(speed_m_s), speed_cap_m_s(mask, free, current_speed_m_s, period_s));
    return out;
  }
  // Blocked: the nearest free arc, either gear.
  const double slow = std::min(std::abs(speed_m_s), mask.redirect_speed_m_s);
  const double slow_needed_m = std::max(slow * slow / (2.0 * mask.brake_m_s2) + drift_m, mask.min_travel_m) + mask.step_m;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const double gear : {direction, -direction}) {
    for (int i = 0; i < mask.arcs; ++i) {
      const double share = mask.arcs == 1 ? 0.0 : -1.0 + 2.0 * i / (mask.arcs - 1);
      const double candidate_rad = share * vehicle.max_steer_rad;
      const double cost = std::abs(candidate_rad - steer_rad) / vehicle.max_steer_rad + (gear == direction ? 0.0 : 2.0);
      if (cost >= best_cost) continue;
      const double travel = arc_travel_m(scan, vehicle, mask, current_steer_rad, candidate_rad, gear, slow_needed_m);
      if (travel < mask.min_travel_m) continue;
      const double cap = speed_cap_m_s(mask, travel, current_speed_m_s, period_s);
      if (cap <= 0.0) continue;
      best_cost = cost;
      out = {candidate_rad, gear * std::min(slow, cap), true};
    }
  }
  return out;
}

}  // namespace parkrl
