#include "core/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace parkrl {
namespace {

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrap_angle_rad(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(-kPi / 2 - 2 * kPi), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(0.25), 0.25, 1e-15);
}

TEST(Geometry, BoxCornersAndContains) {
  const OrientedBox b{{1.0, 2.0}, kPi / 2, 4.0, 2.0};  // long axis along +Y
  const auto c = b.corners();
  EXPECT_NEAR(c[0].x(), 0.0, 1e-12);  // front-left: front is +Y, left is -X
  EXPECT_NEAR(c[0].y(), 4.0, 1e-12);
  EXPECT_TRUE(b.contains({1.9, 3.9}));
  EXPECT_FALSE(b.contains({2.1, 2.0}));
}

TEST(Geometry, OverlapSeparatingAxis) {
  const OrientedBox a{{0, 0}, 0.0, 2.0, 2.0};
  EXPECT_TRUE(overlaps(a, {{1.9, 0}, 0.0, 2.0, 2.0}));
  EXPECT_FALSE(overlaps(a, {{2.0, 0}, 0.0, 2.0, 2.0}));  // touching is not overlapping
  // A diamond whose corner reaches x = 1 + sqrt(2) - 0.01 from centre 2.4.
  EXPECT_TRUE(overlaps(a, {{2.4, 0}, kPi / 4, 2.0, 2.0}));
  EXPECT_FALSE(overlaps(a, {{2.5, 0}, kPi / 4, 2.0, 2.0}));
}

TEST(Geometry, IntersectionAreaOfBoxes) {
  const OrientedBox unit{{0.0, 0.0}, 0.0, 2.0, 2.0};
  EXPECT_NEAR(intersection_area_m2(unit, unit), 4.0, 1e-12);
  EXPECT_NEAR(intersection_area_m2(unit, {{1.0, 0.0}, 0.0, 2.0, 2.0}), 2.0, 1e-12);
  EXPECT_NEAR(intersection_area_m2(unit, {{1.0, 1.0}, 0.0, 2.0, 2.0}), 1.0, 1e-12);
  EXPECT_EQ(intersection_area_m2(unit, {{3.0, 0.0}, 0.0, 2.0, 2.0}), 0.0);
  // A square turned 45 deg inside a large one, and the reverse.
  const OrientedBox diamond{{0.0, 0.0}, kPi / 4, 1.0, 1.0};
  EXPECT_NEAR(intersection_area_m2(unit, diamond), 1.0, 1e-12);
  EXPECT_NEAR(intersection_area_m2(diamond, unit), 1.0, 1e-12);
  // Two squares of side s = 2, one turned 45 deg: an octagon of area 2 (sqrt 2 - 1) s^2.
  EXPECT_NEAR(intersection_area_m2(unit, {{0.0, 0.0}, kPi / 4, 2.0, 2.0}), 8.0 * (std::sqrt(2.0) - 1.0), 1e-12);
}

TEST(Geometry, PolylineWalkAndOffset) {
  const Polyline line{{0, 0}, {10, 0}, {10, 10}};
  EXPECT_DOUBLE_EQ(polyline_length_m(line), 20.0);
  EXPECT_TRUE(polyline_point_at(line, 15.0).isApprox(Vec2(10, 5)));
  EXPECT_TRUE(polyline_dir_at(line, 12.0).isApprox(Vec2(0, 1)));
  const Polyline right = polyline_offset_right({{0, 0}, {10, 0}}, 2.0);
  EXPECT_TRUE(right[0].isApprox(Vec2(0, -2)));
  const PolylineProjection p = polyline_project(line, {12, 4});
  EXPECT_NEAR(p.s_m, 14.0, 1e-12);
  EXPECT_NEAR(p.distance_m, 2.0, 1e-12);
  const Polyline sub = polyline_subpart(line, 5.0, 15.0);
  ASSERT_EQ(sub.size(), 3u);
  EXPECT_TRUE(sub[1].isApprox(Vec2(10, 0)));
}

}  // namespace
}  // namespace parkrl

namespace parkrl {
namespace {

TEST(Geometry, BoxDistance) {
  const OrientedBox a{{0.0, 0.0}, 0.0, 4.0, 2.0};
  // Side by side, 1 m gap between facing edges.
  EXPECT_NEAR(box_distance_m(a, {{0.0, 3.0}, 0.0, 4.0, 2.0}), 1.0, 1e-12);
  // Corner to corner on the diagonal: gap (1, 1).
  EXPECT_NEAR(box_distance_m(a, {{5.0, 3.0}, 0.0, 4.0, 2.0}), std::sqrt(2.0), 1e-12);
  // A box turned 45 deg whose corner points at a's right edge, 0.5 m away.
  const double half_diag = std::sqrt(2.0) / 2.0;
  EXPECT_NEAR(box_distance_m(a, {{2.0 + 0.5 + half_diag, 0.0}, std::numbers::pi / 4, 1.0, 1.0}), 0.5, 1e-12);
  EXPECT_EQ(box_distance_m(a, {{1.0, 0.5}, 0.3, 2.0, 2.0}), 0.0);  // overlapping
}

}  // namespace
}  // namespace parkrl
