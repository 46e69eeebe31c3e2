// Planar geometry in the ground frame: X east, Y north, metres; headings in
// radians from +X, counter-clockwise (docs/rarlap/paper.md's ground frame).
// Pure values and functions; thread-safe.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <vector>

namespace parkrl {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = 3.14159265358979323846;
inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
double wrap_angle_rad(double angle_rad);
// Wraps degrees to [0, 360) (SUMO's angle range).
inline double wrap_deg_360(double deg) {
  while (deg < 0.0) deg += 360.0;
  while (deg >= 360.0) deg -= 360.0;
  return deg;
}

// Unit vector of a heading.
inline Vec2 heading_dir(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad)}; }

// A planar pose: position and heading in the ground frame.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;

  Vec2 position() const { return {x_m, y_m}; }
  bool operator==(const Pose2&) const = default;
};

// A rectangle: centre, heading of its length axis, full length and width.
struct OrientedBox {
  Vec2 centre_m = Vec2::Zero();
  double heading_rad = 0.0;
  double length_m = 0.0;  // along heading
  double width_m = 0.0;   // across heading

  // Corners counter-clockwise, starting front-left.
  std::array<Vec2, 4> corners() const;
  bool contains(const Vec2& p_m) const;
  double area_m2() const { return length_m * width_m; }
  // Distance from the box to a point; 0 inside.
  double distance_m(const Vec2& p_m) const;
};

// True when the two boxes share interior area (separating-axis test);
// touching edges do not count.
bool overlaps(const OrientedBox& a, const OrientedBox& b);

// Distance between two boxes; 0 when they overlap or touch. For two disjoint
// convex polygons the nearest points include a corner of one of them.
double box_distance_m(const OrientedBox& a, const OrientedBox& b);

// Area shared by two boxes (convex clipping, allocation-free: the parking
// check runs every step).
double intersection_area_m2(const OrientedBox& a, const OrientedBox& b);

// Axis-aligned bounds.
struct Bounds2 {
  Vec2 min_m{0.0, 0.0};
  Vec2 max_m{0.0, 0.0};
  bool contains(const Vec2& p) const {
    return p.x() >= min_m.x() && p.y() >= min_m.y() && p.x() <= max_m.x() && p.y() <= max_m.y();
  }
  void expand(const Vec2& p);
  void expand(const OrientedBox& box);
  static Bounds2 empty();
  bool is_empty() const { return min_m.x() > max_m.x(); }
};

// A polyline (SUMO lane shape).
using Polyline = std::vector<Vec2>;

double polyline_length_m(const Polyline& line);
// Point at arc length s (clamped to [0, length]).
Vec2 polyline_point_at(const Polyline& line, double s_m);
// Unit direction of the segment that contains arc length s.
Vec2 polyline_dir_at(const Polyline& line, double s_m);
// The piece of the line between arc lengths s0 <= s1.
Polyline polyline_subpart(const Polyline& line, double s0_m, double s1_m);
// Every vertex moved sideways by offset (positive: to the right of the
// direction of travel, as SUMO's PositionVector::move2side), with mitred joints.
Polyline polyline_offset_right(const Polyline& line, double offset_m);
// Arc length of the point of the line nearest to p, and the squared distance.
struct PolylineProjection {
  double s_m = 0.0;
  double distance_m = 0.0;
  Vec2 point_m = Vec2::Zero();
};
PolylineProjection polyline_project(const Polyline& line, const Vec2& p_m);
// The strip of the given width along each segment of the line, one box a
// segment (a lane's drivable corridor).
std::vector<OrientedBox> polyline_strips(const Polyline& line, double width_m);

}  // namespace parkrl
