#include "env/action_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/geometry.h"
#include "env/map_lines.h"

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
// travelled the signed arc length `d_m` at curvature `k_per_m`, with the
// cosine and sine of its heading (computed once: the footprint's clearance
// rotates by them).
struct ArcPose {
  Pose2 pose;
  double cos_heading, sin_heading;
};

ArcPose pose_along_arc(double d_m, double k_per_m, double wheelbase_m) {
  const double theta = k_per_m * d_m;
  const double c = std::cos(theta), s = std::sin(theta);
  double x = d_m, y = 0.5 * k_per_m * d_m * d_m;  // the straight limit
  if (std::abs(k_per_m) > 1e-9) {
    x = s / k_per_m;
    y = (1.0 - c) / k_per_m;
  }
  const double h = 0.5 * wheelbase_m;
  return {{-h + x + h * c, y + h * s, theta}, c, s};
}

// The scan's hit `i` (car frame) in the footprint's frame at `at`.
Vec2 in_footprint_frame(const Scan& scan, size_t i, const ArcPose& at) {
  const double px = scan.point_car_m[i].x() - at.pose.x_m, py = scan.point_car_m[i].y() - at.pose.y_m;
  return {at.cos_heading * px + at.sin_heading * py, -at.sin_heading * px + at.cos_heading * py};
}

double min_clearance_m(const Scan& scan, const ArcPose& at, double half_length_m, double half_width_m) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scan.point_car_m.size(); ++i) {
    if (!scan.hit(i)) continue;
    best = std::min(best, clearance_to_box_m(in_footprint_frame(scan, i, at), half_length_m, half_width_m));
  }
  return best;
}

// Whether min_clearance_m(...) < floor_m, found without the whole minimum:
// the first hit nearer than the floor ends the search, and a hit whose
// larger axis gap is already at the floor needs no hypot (hypot(a, b) >=
// max(a, b)). The same answer, bit for bit, in a fraction of the time: the
// mask asks this for every sample of every arc it scores.
bool clearance_below(const Scan& scan, const ArcPose& at, double half_length_m, double half_width_m,
                     double floor_m) {
  for (size_t i = 0; i < scan.point_car_m.size(); ++i) {
    if (!scan.hit(i)) continue;
    const Vec2 q = in_footprint_frame(scan, i, at);
    const double dx = std::abs(q.x()) - half_length_m, dy = std::abs(q.y()) - half_width_m;
    if (dx <= 0.0 && dy <= 0.0) {
      if (std::max(dx, dy) < floor_m) return true;
      continue;
    }
    const double gap_x = std::max(dx, 0.0), gap_y = std::max(dy, 0.0);
    if (std::max(gap_x, gap_y) >= floor_m) continue;
    if (std::hypot(gap_x, gap_y) < floor_m) return true;
  }
  return false;
}

// The clearance below which the footprint counts as blocked: the margin, or
// the car's clearance now when that is already smaller. The same for every
// arc of a decision, so computed once.
double blocked_below_m(const Scan& scan, const VehicleParams& vehicle, const ActionMaskConfig& mask) {
  return std::min(mask.margin_m, min_clearance_m(scan, {{0.0, 0.0, 0.0}, 1.0, 0.0}, 0.5 * vehicle.length_m, 0.5 * vehicle.width_m) - 1e-3);
}

// free_travel_m with its threshold given and its horizon at most `horizon_m`.
double travel_m(const Scan& scan, const VehicleParams& vehicle, const ActionMaskConfig& mask, double floor_m,
                double steer_rad, double direction, double horizon_m) {
  const double half_length = 0.5 * vehicle.length_m, half_width = 0.5 * vehicle.width_m;
  const double k = std::tan(std::clamp(steer_rad, -vehicle.max_steer_rad, vehicle.max_steer_rad)) / vehicle.wheelbase_m;
  const double sign = direction >= 0.0 ? 1.0 : -1.0;
  const int samples = static_cast<int>(std::ceil(horizon_m / mask.step_m));
  for (int i = 1; i <= samples; ++i) {
    const double d = std::min(i * mask.step_m, horizon_m);
    if (clearance_below(scan, pose_along_arc(sign * d, k, vehicle.wheelbase_m), half_length, half_width, floor_m))
      return (i - 1) * mask.step_m;
  }
  return horizon_m;
}

// The speed the car can brake from within `free_m`, this decision's travel
// at about its current speed taken off first.
double speed_cap_m_s(const ActionMaskConfig& mask, double free_m, double current_speed_m_s, double period_s) {
  const double room = std::max(0.0, free_m - std::abs(current_speed_m_s) * period_s);
  const double cap = std::sqrt(2.0 * mask.brake_m_s2 * room);
  return cap < 0.05 ? 0.0 : cap;
}

}  // namespace

double free_travel_m(const Scan& scan, const VehicleParams& vehicle, double steer_rad, double direction,
                     const ActionMaskConfig& mask) {
  return travel_m(scan, vehicle, mask, blocked_below_m(scan, vehicle, mask), steer_rad, direction, mask.horizon_m);
}

ActionMaskConfig mask_near_slot(const ActionMaskConfig& mask, const ScenarioTarget& target, const Pose2& body) {
  ActionMaskConfig out = mask;
  if (mask.slot_margin_m >= 0.0 && target.box.distance_m({body.x_m, body.y_m}) <= mask.slot_within_m &&
      (!mask.slot_margin_parallel_only || is_parallel_slot(target))) {
    out.margin_m = mask.slot_margin_m;
    if (mask.slot_speed_margin_s >= 0.0) out.speed_margin_s = mask.slot_speed_margin_s;
  }
  return out;
}

double margin_at_speed_m(const ActionMaskConfig& mask, double speed_m_s) {
  return mask.margin_m + mask.speed_margin_s * std::abs(speed_m_s);
}

MaskedCommand masked_command(const Scan& scan, const VehicleParams& vehicle, const ActionMaskConfig& mask_at_rest,
                             double current_steer_rad, double current_speed_m_s, double steer_rad, double speed_m_s,
                             double period_s) {
  MaskedCommand out{steer_rad, 0.0, false};
  if (speed_m_s == 0.0) return out;
  ActionMaskConfig mask = mask_at_rest;
  mask.margin_m = margin_at_speed_m(mask_at_rest, current_speed_m_s);
  const double floor = blocked_below_m(scan, vehicle, mask);
  // The free travel of an arc looked at as far as `needed_m`: the lesser of
  // its own and the actuator's current angle's (`current_m`, asked for only
  // when it can matter).
  auto arc_travel_m = [&](double arc_rad, double direction, double needed_m, auto&& current_m) {
    const double horizon = std::min(mask.horizon_m, needed_m);
    const double free = travel_m(scan, vehicle, mask, floor, arc_rad, direction, horizon);
    return free > 0.0 && arc_rad != current_steer_rad ? std::min(free, current_m(horizon)) : free;
  };
  const double direction = speed_m_s > 0.0 ? 1.0 : -1.0;
  const double drift_m = std::abs(current_speed_m_s) * period_s;
  // Only the travel that the commanded speed needs is looked at.
  const double needed_m = speed_m_s * speed_m_s / (2.0 * mask.brake_m_s2) + drift_m + mask.step_m;
  const double free = arc_travel_m(steer_rad, direction,
                                   mask.redirect ? std::max(needed_m, mask.min_travel_m + mask.step_m) : needed_m,
                                   [&](double horizon) {
                                     return travel_m(scan, vehicle, mask, floor, current_steer_rad, direction, horizon);
                                   });
  if (!mask.redirect || free >= std::min(needed_m, mask.min_travel_m)) {
    out.speed_m_s = direction * std::min(std::abs(speed_m_s), speed_cap_m_s(mask, free, current_speed_m_s, period_s));
    return out;
  }
  // Blocked: the nearest free arc, either gear. The actuator's current arc
  // is the same for every candidate of a gear: computed once per gear.
  const double slow = std::min(std::abs(speed_m_s), mask.redirect_speed_m_s);
  const double slow_needed_m = std::max(slow * slow / (2.0 * mask.brake_m_s2) + drift_m, mask.min_travel_m) + mask.step_m;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const double gear : {direction, -direction}) {
    std::optional<double> current_travel;
    auto current_m = [&](double horizon) {
      if (!current_travel) current_travel = travel_m(scan, vehicle, mask, floor, current_steer_rad, gear, horizon);
      return *current_travel;
    };
    for (int i = 0; i < mask.arcs; ++i) {
      const double share = mask.arcs == 1 ? 0.0 : -1.0 + 2.0 * i / (mask.arcs - 1);
      const double candidate_rad = share * vehicle.max_steer_rad;
      const double cost = std::abs(candidate_rad - steer_rad) / vehicle.max_steer_rad + (gear == direction ? 0.0 : 2.0);
      if (cost >= best_cost) continue;
      const double travel = arc_travel_m(candidate_rad, gear, slow_needed_m, current_m);
      if (travel < mask.min_travel_m) continue;
      const double cap = speed_cap_m_s(mask, travel, current_speed_m_s, period_s);
      if (cap <= 0.0) continue;
      best_cost = cost;
      out = {candidate_rad, gear * std::min(slow, cap), true};
    }
  }
  return out;
}

MaskedCommand mask_command_at(const Scan& scan, const RayLayout& layout, const Scenario& scenario,
                              const VehicleParams& vehicle, const ActionMaskConfig& mask, const VehicleState& now,
                              double steer_rad, double speed_m_s, double period_s) {
  const ActionMaskConfig here = mask_near_slot(mask, scenario.target, now.pose);
  // The lot's bounds for the mask alone: the observation keeps the rays as they were.
  std::optional<Scan> bounded;
  if (here.lot_bounds) {
    bounded = scan;
    draw_lot_bounds(scenario.bounds, scenario.target.box, std::numeric_limits<double>::infinity(), now.pose, layout,
                    &*bounded);
  }
  return masked_command(bounded ? *bounded : scan, vehicle, here, now.steer_rad, now.speed_m_s, steer_rad, speed_m_s,
                        period_s);
}

}  // namespace parkrl
