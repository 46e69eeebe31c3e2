#include "core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkrl {

double wrap_angle_rad(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 u = heading_dir(heading_rad) * (0.5 * length_m);
  const Vec2 v = Vec2(-std::sin(heading_rad), std::cos(heading_rad)) * (0.5 * width_m);
  return {centre_m + u + v, centre_m - u + v, centre_m - u - v, centre_m + u - v};
}

double OrientedBox::distance_m(const Vec2& p_m) const {
  const Vec2 d = p_m - centre_m;
  const Vec2 u = heading_dir(heading_rad);
  const Vec2 v(-u.y(), u.x());
  const double dx = std::max(0.0, std::abs(d.dot(u)) - 0.5 * length_m);
  const double dy = std::max(0.0, std::abs(d.dot(v)) - 0.5 * width_m);
  return std::hypot(dx, dy);
}

bool OrientedBox::contains(const Vec2& p_m) const {
  const Vec2 d = p_m - centre_m;
  const Vec2 u = heading_dir(heading_rad);
  const Vec2 v(-u.y(), u.x());
  return std::abs(d.dot(u)) <= 0.5 * length_m && std::abs(d.dot(v)) <= 0.5 * width_m;
}

namespace {
// Half extent of a box projected on a unit axis.
double projected_radius(const OrientedBox& b, const Vec2& axis) {
  const Vec2 u = heading_dir(b.heading_rad);
  const Vec2 v(-u.y(), u.x());
  return 0.5 * b.length_m * std::abs(u.dot(axis)) + 0.5 * b.width_m * std::abs(v.dot(axis));
}
}  // namespace

double box_distance_m(const OrientedBox& a, const OrientedBox& b) {
  if (overlaps(a, b)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& c : a.corners()) d = std::min(d, b.distance_m(c));
  for (const Vec2& c : b.corners()) d = std::min(d, a.distance_m(c));
  return d;
}

bool overlaps(const OrientedBox& a, const OrientedBox& b) {
  // Separating axes of two rectangles: the two edge normals of each.
  const Vec2 ua = heading_dir(a.heading_rad);
  const Vec2 ub = heading_dir(b.heading_rad);
  const std::array<Vec2, 4> axes = {ua, Vec2(-ua.y(), ua.x()), ub, Vec2(-ub.y(), ub.x())};
  const Vec2 d = b.centre_m - a.centre_m;
  constexpr double kTouch_m = 1e-9;
  for (const Vec2& axis : axes) {
    if (std::abs(d.dot(axis)) >= projected_radius(a, axis) + projected_radius(b, axis) - kTouch_m) {
      return false;
    }
  }
  return true;
}

void Bounds2::expand(const Vec2& p) {
  min_m = min_m.cwiseMin(p);
  max_m = max_m.cwiseMax(p);
}

void Bounds2::expand(const OrientedBox& box) {
  for (const Vec2& c : box.corners()) expand(c);
}

Bounds2 Bounds2::empty() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {Vec2(inf, inf), Vec2(-inf, -inf)};
}

double polyline_length_m(const Polyline& line) {
  double length = 0.0;
  for (size_t i = 1; i < line.size(); ++i) length += (line[i] - line[i - 1]).norm();
  return length;
}

Vec2 polyline_point_at(const Polyline& line, double s_m) {
  if (line.empty()) return Vec2::Zero();
  double walked = 0.0;
  for (size_t i = 1; i < line.size(); ++i) {
    const double seg = (line[i] - line[i - 1]).norm();
    if (walked + seg >= s_m && seg > 0.0) {
      const double t = std::clamp((s_m - walked) / seg, 0.0, 1.0);
      return line[i - 1] + t * (line[i] - line[i - 1]);
    }
    walked += seg;
  }
  return s_m <= 0.0 ? line.front() : line.back();
}

Vec2 polyline_dir_at(const Polyline& line, double s_m) {
  double walked = 0.0;
  Vec2 dir(1.0, 0.0);
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec2 d = line[i] - line[i - 1];
    const double seg = d.norm();
    if (seg <= 0.0) continue;
    dir = d / seg;
    if (walked + seg >= s_m) break;
    walked += seg;
  }
  return dir;
}

Polyline polyline_subpart(const Polyline& line, double s0_m, double s1_m) {
  Polyline out{polyline_point_at(line, s0_m)};
  double walked = 0.0;
  for (size_t i = 1; i < line.size(); ++i) {
    walked += (line[i] - line[i - 1]).norm();
    if (walked > s0_m && walked < s1_m) out.push_back(line[i]);
  }
  out.push_back(polyline_point_at(line, s1_m));
  return out;
}

Polyline polyline_offset_right(const Polyline& line, double offset_m) {
  if (line.size() < 2) return line;
  auto right_normal = [&](size_t i) {  // of segment i -> i+1
    const Vec2 d = (line[i + 1] - line[i]).normalized();
    return Vec2(d.y(), -d.x());
  };
  Polyline out(line.size());
  out.front() = line.front() + offset_m * right_normal(0);
  out.back() = line.back() + offset_m * right_normal(line.size() - 2);
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    const Vec2 n = (right_normal(i - 1) + right_normal(i)).normalized();
    const double cos_half = std::max(0.1, n.dot(right_normal(i)));
    out[i] = line[i] + (offset_m / cos_half) * n;
  }
  return out;
}

std::vector<OrientedBox> polyline_strips(const Polyline& line, double width_m) {
  std::vector<OrientedBox> strips;
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec2 d = line[i] - line[i - 1];
    strips.push_back({0.5 * (line[i] + line[i - 1]), std::atan2(d.y(), d.x()), d.norm(), width_m});
  }
  return strips;
}

PolylineProjection polyline_project(const Polyline& line, const Vec2& p_m) {
  PolylineProjection best;
  best.distance_m = std::numeric_limits<double>::infinity();
  if (line.size() == 1) return {0.0, (p_m - line[0]).norm(), line[0]};
  double walked = 0.0;
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1];
    const Vec2 d = line[i] - a;
    const double seg2 = d.squaredNorm();
    const double t = seg2 > 0.0 ? std::clamp((p_m - a).dot(d) / seg2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + t * d;
    const double dist = (p_m - q).norm();
    if (dist < best.distance_m) best = {walked + t * std::sqrt(seg2), dist, q};
    walked += std::sqrt(seg2);
  }
  return best;
}

// Sutherland-Hodgman: clip a's corners by each edge of b (both
// counter-clockwise). A convex quad cut by 4 half-planes has at most 8 corners.
// Written here because the packaged polygon libraries allocate per call.
double intersection_area_m2(const OrientedBox& a, const OrientedBox& b) {
  constexpr int kMax = 12;
  std::array<Vec2, kMax> poly{};
  std::array<Vec2, kMax> next{};
  const std::array<Vec2, 4> ca = a.corners();
  const std::array<Vec2, 4> cb = b.corners();
  int n = 4;
  for (int i = 0; i < 4; ++i) poly[i] = ca[i];
  for (int e = 0; e < 4 && n > 0; ++e) {
    const Vec2 p0 = cb[e];
    const Vec2 edge = cb[(e + 1) % 4] - p0;
    // Inside means left of the edge (counter-clockwise polygon).
    auto side = [&](const Vec2& p) { return edge.x() * (p.y() - p0.y()) - edge.y() * (p.x() - p0.x()); };
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Vec2& cur = poly[i];
      const Vec2& prev = poly[(i + n - 1) % n];
      const double s_cur = side(cur);
      const double s_prev = side(prev);
      if ((s_cur >= 0.0) != (s_prev >= 0.0)) {
        const double t = s_prev / (s_prev - s_cur);
        if (m < kMax) next[m++] = prev + t * (cur - prev);
      }
      if (s_cur >= 0.0 && m < kMax) next[m++] = cur;
    }
    poly = next;
    n = m;
  }
  double twice_area = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    twice_area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(twice_area);
}

}  // namespace parkrl
