// The footprint checker against a brute-force polygon intersection over
// every static, on random lots and random car poses.
#include "plan/footprint_checker.h"

#include <gtest/gtest.h>

#include <random>

namespace parkrl {
namespace {

// Segment-segment intersection (touching counts).
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    const double v = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    return (v > 1e-12) - (v < -1e-12);
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 != o2 && o3 != o4;
}

// Two convex quadrilaterals intersect when two edges cross or one holds a corner of the other.
bool polygons_intersect(const OrientedBox& p, const OrientedBox& q) {
  const auto a = p.corners(), b = q.corners();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (segments_cross(a[i], a[(i + 1) % 4], b[j], b[(j + 1) % 4])) return true;
    }
  }
  return p.contains(b[0]) || q.contains(a[0]);
}

Scenario random_lot(std::mt19937_64& gen, int statics) {
  Scenario sc;
  sc.bounds.min_m = {0.0, 0.0};
  sc.bounds.max_m = {40.0, 30.0};
  std::uniform_real_distribution<double> x(0.0, 40.0), y(0.0, 30.0), th(-kPi, kPi), size(0.3, 5.0);
  for (int i = 0; i < statics; ++i) {
    sc.statics.push_back({"s" + std::to_string(i), StaticKind::kParkedCar, {{x(gen), y(gen)}, th(gen), size(gen), size(gen)}});
  }
  return sc;
}

TEST(FootprintChecker, AgreesWithBruteForcePolygonIntersection) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> x(-2.0, 42.0), y(-2.0, 32.0), th(-kPi, kPi);
  int collisions = 0, frees = 0;
  for (int lot = 0; lot < 20; ++lot) {
    const Scenario sc = random_lot(gen, 40);
    for (double margin : {0.0, 0.15}) {
      const FootprintChecker checker(sc, 4.6, 1.9, margin);
      for (int i = 0; i < 2000; ++i) {
        const Pose2 pose{x(gen), y(gen), th(gen)};
        const OrientedBox car{pose.position(), pose.heading_rad, 4.6, 1.9};
        const OrientedBox grown{pose.position(), pose.heading_rad, 4.6 + 2 * margin, 1.9 + 2 * margin};
        bool expected = true;
        for (const Vec2& c : car.corners()) expected = expected && sc.bounds.contains(c);
        for (const StaticBox& s : sc.statics) expected = expected && !polygons_intersect(grown, s.box);
        ASSERT_EQ(checker.free(pose), expected) << "lot " << lot << " pose " << pose.x_m << " " << pose.y_m << " "
                                                << pose.heading_rad << " margin " << margin;
        (expected ? frees : collisions) += 1;
      }
    }
  }
  EXPECT_GT(collisions, 5000);  // both outcomes are well represented
  EXPECT_GT(frees, 5000);
}

TEST(FootprintChecker, SmallerMarginQueries) {
  Scenario sc;
  sc.bounds.min_m = {-20, -20};
  sc.bounds.max_m = {20, 20};
  sc.statics.push_back({"wall", StaticKind::kWall, {{0.0, 1.2}, 0.0, 10.0, 0.2}});  // face at y = 1.1
  const FootprintChecker checker(sc, 4.6, 1.9, 0.2);
  const Pose2 near{0.0, 0.0, 0.0};  // car's side at y = 0.95: 0.15 m from the wall
  EXPECT_FALSE(checker.free(near));
  EXPECT_TRUE(checker.free_with_margin(near, 0.1));
  EXPECT_FALSE(checker.free_with_margin(near, 0.16));
}

}  // namespace
}  // namespace parkrl
