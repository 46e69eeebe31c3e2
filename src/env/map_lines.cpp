#include "env/map_lines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace parkrl {

void draw_map_line(const Vec2& a, const Vec2& b, const Pose2& body, const RayLayout& layout, Scan* scan) {
  // The segment in the car frame (the body centre at the origin, x forward).
  const double c = std::cos(body.heading_rad), s = std::sin(body.heading_rad);
  const auto to_car = [&](const Vec2& p) {
    const Vec2 d = p - Vec2(body.x_m, body.y_m);
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  const Vec2 p0 = to_car(a), e = to_car(b) - p0;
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

void draw_lot_bounds(const Bounds2& bounds, const OrientedBox& near, double within_m, const Pose2& body,
                     const RayLayout& layout, Scan* scan) {
  if (bounds.is_empty()) return;
  const std::array<Vec2, 4> corner = {bounds.min_m, Vec2(bounds.max_m.x(), bounds.min_m.y()), bounds.max_m,
                                      Vec2(bounds.min_m.x(), bounds.max_m.y())};
  // How far in from each side (bottom, right, top, left) the box comes nearest.
  std::array<double, 4> gap_m;
  gap_m.fill(std::numeric_limits<double>::infinity());
  for (const Vec2& c : near.corners()) {
    gap_m[0] = std::min(gap_m[0], c.y() - bounds.min_m.y());
    gap_m[1] = std::min(gap_m[1], bounds.max_m.x() - c.x());
    gap_m[2] = std::min(gap_m[2], bounds.max_m.y() - c.y());
    gap_m[3] = std::min(gap_m[3], c.x() - bounds.min_m.x());
  }
  for (int k = 0; k < 4; ++k) {
    if (gap_m[k] <= within_m) draw_map_line(corner[k], corner[(k + 1) % 4], body, layout, scan);
  }
}

}  // namespace parkrl
