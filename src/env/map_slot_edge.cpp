#include "env/map_slot_edge.h"

#include <cmath>
#include <limits>

namespace parkrl {

std::array<Vec2, 2> slot_back_edge(const ScenarioTarget& target, double extend_m) {
  const std::array<Vec2, 4> c = target.box.corners();
  // The side whose middle lies furthest in, from the aisle end through the centre.
  const Vec2 in = target.box.centre_m - target.aisle_end_m;
  int far = 0;
  double far_m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const double d = (0.5 * (c[i] + c[(i + 1) % 4]) - target.aisle_end_m).dot(in);
    if (d > far_m) far_m = d, far = i;
  }
  const Vec2 a = c[far], b = c[(far + 1) % 4];
  const Vec2 along = (b - a).normalized();
  return {a - extend_m * along, b + extend_m * along};
}

bool draws_map_slot_edge(const EnvConfig& config, const ScenarioTarget& target) {
  return config.map_slot_edge && is_parallel_slot(target);
}

StaticBox map_slot_edge_curb(const ScenarioTarget& target) {
  constexpr double kDepth_m = 0.3;
  const std::array<Vec2, 2> e = slot_back_edge(target, kMapSlotEdgeExtend_m);
  const Vec2 middle = 0.5 * (e[0] + e[1]);
  const Vec2 out = (middle - target.box.centre_m).normalized();
  const Vec2 along = e[1] - e[0];
  return {"map_slot_edge", StaticKind::kCurb,
          {middle + 0.5 * kDepth_m * out, std::atan2(along.y(), along.x()), along.norm(), kDepth_m}};
}

void draw_slot_back_edge(const ScenarioTarget& target, const Pose2& body, const RayLayout& layout,
                         double curb_height_m, Scan* scan) {
  if (layout.mount_height_m > curb_height_m) return;
  const std::array<Vec2, 2> edge = slot_back_edge(target, kMapSlotEdgeExtend_m);
  // The edge in the car frame (the body centre at the origin, x forward).
  const double c = std::cos(body.heading_rad), s = std::sin(body.heading_rad);
  const auto to_car = [&](const Vec2& p) {
    const Vec2 d = p - Vec2(body.x_m, body.y_m);
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  const Vec2 p0 = to_car(edge[0]), e = to_car(edge[1]) - p0;
  for (size_t i = 0; i < layout.rays.size() && i < scan->range_m.size(); ++i) {
    const RaySpec& ray = layout.rays[i];
    const Vec2 o(ray.x_m, ray.y_m), d(std::cos(ray.angle_rad), std::sin(ray.angle_rad));
    // o + t d = p0 + u e: Cramer's rule on [d, -e] [t, u]^T = p0 - o.
    const double det = -d.x() * e.y() + d.y() * e.x();
    if (std::abs(det) < 1e-12) continue;
    const Vec2 r = p0 - o;
    const double t = (-r.x() * e.y() + r.y() * e.x()) / det;
    const double u = (d.x() * r.y() - d.y() * r.x()) / det;
    if (t < 0.0 || u < 0.0 || u > 1.0 || t >= scan->range_m[i]) continue;
    scan->range_m[i] = t;
    scan->hit_static[i] = Scan::kMapLine;
    if (i < scan->hit_moving.size()) scan->hit_moving[i] = -1;
    if (i < scan->radial_velocity_m_s.size()) scan->radial_velocity_m_s[i] = 0.0;
    scan->point_car_m[i] = {o.x() + t * d.x(), o.y() + t * d.y(), layout.mount_height_m};
  }
}

}  // namespace parkrl
