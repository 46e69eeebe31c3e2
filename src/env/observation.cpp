#include "env/observation.h"

#include <algorithm>
#include <cmath>

#include "env/route_guide.h"
#include "sim/parking_check.h"

namespace parkrl {

namespace {

// rarlap positions are clipped to a box far larger than any lot.
constexpr float kMaxCoordinateM = 1000.0f;
constexpr float kMaxDistanceM = 2000.0f;
// slot: corner coordinates are divided by this (a manoeuvre's reach).
constexpr double kSlotScaleM = 10.0;

float clip(double v, float lo, float hi) { return std::clamp(static_cast<float>(v), lo, hi); }

}  // namespace

int observation_size(ObservationKind kind, int ray_count, int action_size) {
  switch (kind) {
    case ObservationKind::kRarlap: return 3 + 3 + ray_count + 1;
    case ObservationKind::kEgo: return 2 + 2 + 1 + 1 + ray_count + action_size;
    case ObservationKind::kGuided: return 2 + 2 + 1 + 1 + ray_count + action_size + kGuideFeatureCount;
    case ObservationKind::kSlot: return 2 + 2 + 1 + 1 + ray_count + action_size + kSlotFeatureCount;
  }
  return 0;
}

void observation_bounds(ObservationKind kind, int ray_count, int action_size, double max_range_m,
                        std::vector<float>* low, std::vector<float>* high) {
  low->clear();
  high->clear();
  auto add = [&](int n, float lo, float hi) {
    low->insert(low->end(), n, lo);
    high->insert(high->end(), n, hi);
  };
  if (kind == ObservationKind::kRarlap) {
    add(6, -kMaxCoordinateM, kMaxCoordinateM);
    add(ray_count, 0.0f, static_cast<float>(max_range_m));
    add(1, 0.0f, kMaxDistanceM);
  } else {
    add(6, -1.0f, 1.0f);
    add(ray_count, 0.0f, 1.0f);
    add(action_size, -1.0f, 1.0f);
    if (kind == ObservationKind::kGuided) add(kGuideFeatureCount, -1.0f, 1.0f);
    if (kind == ObservationKind::kSlot) add(kSlotFeatureCount, -1.0f, 1.0f);
  }
}

OrientedBox slot_facing_in(const ScenarioTarget& target) {
  OrientedBox box = target.box;
  const Vec2 in = box.centre_m - target.aisle_end_m;  // from the aisle end to the centre
  // The aisle end on a short side (bay, angled stall): inwards is towards
  // the centre. On a long side (parallel slot) there is no inwards along
  // the axis, and the first goal heading is the lane's direction.
  const bool bay_like = !is_parallel_slot(target);
  if (!bay_like && target.goal_headings_rad.empty()) return box;
  const double into_rad = bay_like ? std::atan2(in.y(), in.x()) : target.goal_headings_rad.front();
  if (std::cos(box.heading_rad - into_rad) < 0.0) box.heading_rad = wrap_angle_rad(box.heading_rad + kPi);
  return box;
}

TargetInCarFrame target_in_car_frame(const Pose2& car, const ScenarioTarget& target) {
  const Vec2 d = target.box.centre_m - Vec2(car.x_m, car.y_m);
  const double c = std::cos(car.heading_rad);
  const double s = std::sin(car.heading_rad);
  return {{c * d.x() + s * d.y(), -s * d.x() + c * d.y()},
          signed_heading_error_rad(car.heading_rad, target.goal_headings_rad)};
}

void build_observation(ObservationKind kind, const ObservationInput& in, float* out) {
  const VehicleState& s = *in.state;
  const Scan& scan = *in.scan;
  const int rays = static_cast<int>(scan.range_m.size());
  int k = 0;
  if (kind == ObservationKind::kRarlap) {
    const Vec2 goal = in.target->box.centre_m;
    out[k++] = clip(s.pose.x_m, -kMaxCoordinateM, kMaxCoordinateM);
    out[k++] = clip(s.pose.y_m, -kMaxCoordinateM, kMaxCoordinateM);
    out[k++] = in.config->rarlap_observe_heading ? static_cast<float>(s.pose.heading_rad) : 0.0f;
    out[k++] = clip(goal.x(), -kMaxCoordinateM, kMaxCoordinateM);
    out[k++] = clip(goal.y(), -kMaxCoordinateM, kMaxCoordinateM);
    out[k++] = 0.0f;
    for (int i = 0; i < rays; ++i) out[k++] = clip(scan.range_m[i], 0.0f, static_cast<float>(scan.max_range_m));
    out[k++] = clip((goal - Vec2(s.pose.x_m, s.pose.y_m)).norm(), 0.0f, kMaxDistanceM);
    return;
  }
  const EnvConfig& cfg = *in.config;
  const TargetInCarFrame t = target_in_car_frame(s.pose, *in.target);
  const double inv_d = 1.0 / cfg.max_target_distance_m;
  out[k++] = clip(t.offset_m.x() * inv_d, -1.0f, 1.0f);
  out[k++] = clip(t.offset_m.y() * inv_d, -1.0f, 1.0f);
  out[k++] = clip(std::cos(t.heading_error_rad), -1.0f, 1.0f);
  out[k++] = clip(std::sin(t.heading_error_rad), -1.0f, 1.0f);
  const double max_speed = s.speed_m_s >= 0.0 ? in.vehicle->max_speed_m_s : in.vehicle->max_reverse_speed_m_s;
  out[k++] = clip(s.speed_m_s / max_speed, -1.0f, 1.0f);
  out[k++] = clip(s.steer_rad / in.vehicle->max_steer_rad, -1.0f, 1.0f);
  const double inv_range = 1.0 / scan.max_range_m;
  for (int i = 0; i < rays; ++i) out[k++] = clip(scan.range_m[i] * inv_range, 0.0f, 1.0f);
  for (int a = 0; a < in.action_size; ++a) out[k++] = clip(in.previous_action[a], -1.0f, 1.0f);
  if (kind != ObservationKind::kSlot) return;
  const double c = std::cos(s.pose.heading_rad);
  const double sn = std::sin(s.pose.heading_rad);
  const double inv_slot = 1.0 / kSlotScaleM;
  auto write_point = [&](const Vec2& p) {
    const Vec2 d = p - Vec2(s.pose.x_m, s.pose.y_m);
    out[k++] = clip((c * d.x() + sn * d.y()) * inv_slot, -1.0f, 1.0f);
    out[k++] = clip((-sn * d.x() + c * d.y()) * inv_slot, -1.0f, 1.0f);
  };
  for (const Vec2& p : slot_facing_in(*in.target).corners()) write_point(p);
  const Pose2& stop = in.last_stop != nullptr ? *in.last_stop : s.pose;
  write_point(stop.position());
  const double dpsi = wrap_angle_rad(stop.heading_rad - s.pose.heading_rad);
  out[k++] = clip(std::cos(dpsi), -1.0f, 1.0f);
  out[k++] = clip(std::sin(dpsi), -1.0f, 1.0f);
}

}  // namespace parkrl
