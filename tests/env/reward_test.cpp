// Reward values on hand-built inputs, one strategy at a time (exact: these
// are sums of the configured constants).
#include "env/reward.h"

#include <gtest/gtest.h>

namespace parkrl {
namespace {

RewardInput at(double distance_m, bool milestone = false) {
  RewardInput in;
  in.distance_m = distance_m;
  in.milestone_reached = milestone;
  return in;
}

TEST(RewardTest, GorPaysOnlyAtTheEnds) {
  const RewardConfig c;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kGor, c, at(12.0)), -0.1);
  RewardInput win = at(0.3);
  win.success = true;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kGor, c, win), 3000.0);
  RewardInput crash = at(5.0);
  crash.crashed = true;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kGor, c, crash), -100.0);
}

TEST(RewardTest, DprFallsWithDistance) {
  const RewardConfig c;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kDpr, c, at(0.0)), 0.1);
  EXPECT_NEAR(reward(RewardKind::kDpr, c, at(10.0)), 0.0, 1e-12);
  EXPECT_NEAR(reward(RewardKind::kDpr, c, at(25.0)), 0.1 - 0.25, 1e-12);
}

TEST(RewardTest, TheMilestoneSwitchesMar) {
  const RewardConfig c;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kMar, c, at(8.0, false)), -0.1);       // F_L before
  EXPECT_DOUBLE_EQ(reward(RewardKind::kMar, c, at(8.0, true)), 13.0 - 8.0);  // zeta - D after
  EXPECT_DOUBLE_EQ(reward(RewardKind::kMar, c, at(20.0, true)), 13.0 - 20.0);
  RewardInput win = at(0.2, true);
  win.success = true;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kMar, c, win), 3000.0);
}

TEST(RewardTest, PoseIsShapingPlusBonusesAndTimeCost) {
  const RewardConfig c;
  RewardInput in;
  in.potential_before = pose_potential(c, 5.0, 0.5, 0.0);        // -5 - 3 * 0.5
  in.potential_after = pose_potential(c, 4.0, 0.25, 0.5, 1.0);   // -4 - 3 * 0.25 + 0.5 * (5 - 1 * 1 m/s)
  const double shaped = (-4.0 - 0.75 + 0.5 * 4.0) - (-5.0 - 1.5);
  EXPECT_NEAR(reward(RewardKind::kPose, c, in), shaped - 0.05, 1e-12);
  in.success = true;
  EXPECT_NEAR(reward(RewardKind::kPose, c, in), shaped - 0.05 + 100.0, 1e-12);
  in.success = false;
  in.crashed = true;
  in.potential_after = in.potential_before;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kPose, c, in), -0.05 - 50.0);
  // Standing still earns only the time cost, wherever the car stands.
  RewardInput still;
  still.potential_before = still.potential_after = pose_potential(c, 30.0, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(reward(RewardKind::kPose, c, still), -0.05);
  still.standing = true;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kPose, c, still), -0.05) << "no standing cost unless configured";
}

TEST(RewardTest, TheStandingCostChargesAStallNotTheParkedStop) {
  RewardConfig c;
  c.pose_standing_cost = 0.2;
  RewardInput in;
  in.potential_before = in.potential_after = pose_potential(c, 3.0, 0.2, 0.5);
  EXPECT_DOUBLE_EQ(reward(RewardKind::kPose, c, in), -0.05) << "moving";
  in.standing = true;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kPose, c, in), -0.05 - 0.2) << "standing, not parked";
  in.success = true;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kPose, c, in), -0.05 + 100.0) << "the stop that parks";
  in.success = false;
  in.crashed = true;
  EXPECT_DOUBLE_EQ(reward(RewardKind::kPose, c, in), -0.05 - 0.2 - 50.0);
}

}  // namespace
}  // namespace parkrl
