// The pose history: the ring answers poses so many decisions back (the
// start before the episode had them), the features put a pose behind the
// car at negative x in its body frame, and the env appends them after its
// layout's own inputs.
#include "env/pose_history.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "support/spec_env.h"

namespace parkrl {
namespace {

TEST(PoseHistory, AnswersThePoseSoManyDecisionsBackAndTheStartBeforeThat) {
  PoseHistory h(3);
  h.reset({1.0, 0.0, 0.0});
  EXPECT_EQ(h.ago(3), (Pose2{1.0, 0.0, 0.0}));
  for (int i = 2; i <= 5; ++i) h.push({static_cast<double>(i), 0.0, 0.0});  // poses 2, 3, 4, 5: 5 is now
  EXPECT_EQ(h.ago(1), (Pose2{4.0, 0.0, 0.0}));
  EXPECT_EQ(h.ago(3), (Pose2{2.0, 0.0, 0.0}));
  EXPECT_EQ(h.ago(0), (Pose2{5.0, 0.0, 0.0}));
}

TEST(PoseHistory, WritesThePastPoseInTheCarsBodyFrame) {
  PoseHistory h(2);
  h.reset({0.0, 0.0, 0.0});
  h.push({0.0, 1.0, M_PI / 2});  // then the car drove 1 m along +y, facing +y
  h.push({0.0, 2.0, M_PI / 2});  // and 1 m more: where it is now
  std::vector<float> f(2 * kPoseHistoryFeatures);
  write_pose_history({0.0, 2.0, M_PI / 2}, h, {1, 2}, f.data());
  // 1 decision back: 1 m behind the car, same heading.
  EXPECT_NEAR(f[0], -1.0 / kPoseHistoryScaleM, 1e-6);
  EXPECT_NEAR(f[1], 0.0, 1e-6);
  EXPECT_NEAR(f[2], 1.0, 1e-6);
  EXPECT_NEAR(f[3], 0.0, 1e-6);
  // 2 decisions back: 2 m behind, and turned -90 degrees from the car's heading.
  EXPECT_NEAR(f[4], -2.0 / kPoseHistoryScaleM, 1e-6);
  EXPECT_NEAR(f[5], 0.0, 1e-6);
  EXPECT_NEAR(f[6], 0.0, 1e-6);
  EXPECT_NEAR(f[7], -1.0, 1e-6);
}

std::unique_ptr<ParkingEnv> bay_env(const std::vector<int>& history) {
  EnvConfig cfg;
  cfg.observation = ObservationKind::kSlot;
  cfg.pose_history_steps = history;
  return test::spec_env(cfg, "scenarios/bay_easy.yaml", 7);
}

TEST(PoseHistory, TheEnvAppendsItAfterTheLayoutsOwnInputs) {
  auto plain = bay_env({});
  auto with = bay_env({1, 30});
  const int n = plain->spec().observation_size;
  ASSERT_EQ(with->spec().observation_size, n + 2 * kPoseHistoryFeatures);
  std::vector<float> a(n), b(with->spec().observation_size);
  plain->reset(a.data());
  with->reset(b.data());
  const std::vector<float> ahead = {0.0f, 0.8f};  // straight on, forwards
  for (int t = 0; t < 10; ++t) {
    const bool ended = plain->step(ahead.data(), a.data()).terminated;
    ASSERT_EQ(with->step(ahead.data(), b.data()).terminated, ended);
    if (ended) break;
  }
  for (int i = 0; i < n; ++i) EXPECT_EQ(a[i], b[i]) << "input " << i;
  // One decision back: behind the car (negative x); 30 back: the start,
  // further behind than that.
  EXPECT_LT(b[n], 0.0f);
  EXPECT_LT(b[n + kPoseHistoryFeatures], b[n]);
  EXPECT_NEAR(b[n + 2], 1.0f, 1e-3);  // straight on: the same heading
}

}  // namespace
}  // namespace parkrl
