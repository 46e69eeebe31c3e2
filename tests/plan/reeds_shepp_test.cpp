// Reeds-Shepp: parkrl's segments and sampling against OMPL's own lengths and
// known closed-form cases; every one of the 18 word types is met.
#include "plan/reeds_shepp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace parkrl {
namespace {

constexpr double kRadiusM = 4.0;

Pose2 end_of(const Pose2& from, const RsPath& p) {
  std::vector<GearPose> poses;
  rs_sample(from, p, kRadiusM, 0.05, &poses);
  return poses.empty() ? from : poses.back().pose;
}

TEST(ReedsShepp, KnownLengths) {
  ReedsShepp rs(kRadiusM);
  // Straight ahead and straight back: one segment, the distance.
  EXPECT_NEAR(rs.distance_m({0, 0, 0}, {5, 0, 0}), 5.0, 1e-9);
  const RsPath back = rs.path({0, 0, 0}, {-3, 0, 0});
  ASSERT_EQ(back.segments.size(), 1u);
  EXPECT_NEAR(back.segments[0].length_m, -3.0, 1e-9);
  // A quarter circle to the left: pi R / 2.
  const RsPath quarter = rs.path({0, 0, 0}, {kRadiusM, kRadiusM, kPi / 2});
  EXPECT_NEAR(quarter.length_m, kPi * kRadiusM / 2, 1e-6);
  ASSERT_EQ(quarter.segments.size(), 1u);
  EXPECT_EQ(quarter.segments[0].kind, RsSegmentKind::kLeft);
  EXPECT_EQ(quarter.cusps(), 0);
}

TEST(ReedsShepp, SampledPathsEndAtTheGoalWithOmplsLengthForEveryWord) {
  ReedsShepp rs(kRadiusM);
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> xy(-12.0, 12.0), th(-kPi, kPi);
  std::set<int> words;
  for (int i = 0; i < 20000; ++i) {
    const Pose2 a{xy(gen), xy(gen), th(gen)};
    const Pose2 b{xy(gen) * (i % 4 == 0 ? 0.2 : 1.0), xy(gen) * (i % 4 == 0 ? 0.2 : 1.0), th(gen)};
    const RsPath p = rs.path(a, b);
    words.insert(p.word);
    ASSERT_NEAR(p.length_m, rs.distance_m(a, b), 1e-9);
    double sum = 0.0;
    for (const RsSegment& s : p.segments) sum += std::abs(s.length_m);
    ASSERT_NEAR(sum, p.length_m, 1e-9);
    // parkrl integrates OMPL's segments itself: it must land on the goal.
    const Pose2 e = end_of(a, p);
    ASSERT_NEAR(e.x_m, b.x_m, 1e-6) << "pair " << i << " word " << p.word;
    ASSERT_NEAR(e.y_m, b.y_m, 1e-6);
    ASSERT_NEAR(wrap_angle_rad(e.heading_rad - b.heading_rad), 0.0, 1e-6);
  }
  EXPECT_EQ(words.size(), 18u) << "every Reeds-Shepp word type is exercised";
}

TEST(ReedsShepp, SamplesCarryTheGearOfTheirSegment) {
  ReedsShepp rs(kRadiusM);
  const RsPath p = rs.path({0, 0, 0}, {0, 3, 0});  // sideways: needs a cusp
  ASSERT_GE(p.cusps(), 1);
  std::vector<GearPose> poses;
  rs_sample({0, 0, 0}, p, kRadiusM, 0.1, &poses);
  bool forward = false, reverse = false;
  for (const GearPose& g : poses) (g.gear > 0 ? forward : reverse) = true;
  EXPECT_TRUE(forward && reverse);
  for (size_t i = 1; i < poses.size(); ++i) {
    EXPECT_LE((poses[i].pose.position() - poses[i - 1].pose.position()).norm(), 0.1 + 1e-9);
  }
}

}  // namespace
}  // namespace parkrl
