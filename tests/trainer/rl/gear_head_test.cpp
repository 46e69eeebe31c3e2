// The gear head (trainer/rl/gear_head.h): its loss's hand-derived gradient
// against finite differences, its actions, and the property it exists for:
// cloned on two-mode labels, it drives one mode where a Gaussian mean
// averages them into the stop dead band.
#include "trainer/rl/gear_head.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/rng.h"
#include "trainer/rl/ppo.h"

namespace parkrl {
namespace {

constexpr double kBand = 0.15;

TEST(GearHead, LossGradientMatchesFiniteDifferences) {
  Rng rng(3);
  const int m = 6;
  Mat<double> out(kGearHeadOutputs, m), labels(2, m);
  for (int j = 0; j < m; ++j) {
    for (int r = 0; r < kGearHeadOutputs; ++r) out(r, j) = rng.uniform(-1.0, 1.0);
    labels(0, j) = rng.uniform(-1.0, 1.0);
  }
  // Two of each gear.
  labels(1, 0) = 0.6, labels(1, 1) = 0.3, labels(1, 2) = 0.0, labels(1, 3) = -0.1, labels(1, 4) = -0.7, labels(1, 5) = -0.4;
  Mat<double> grad, unused;
  gear_clone_loss<double>(out, labels, kBand, &grad, nullptr);
  const double h = 1e-6;
  for (int j = 0; j < m; ++j) {
    for (int r = 0; r < kGearHeadOutputs; ++r) {
      Mat<double> up = out, down = out;
      up(r, j) += h;
      down(r, j) -= h;
      const double fd = (gear_clone_loss<double>(up, labels, kBand, &unused, nullptr) -
                         gear_clone_loss<double>(down, labels, kBand, &unused, nullptr)) /
                        (2 * h);
      EXPECT_NEAR(grad(r, j), fd, 1e-7) << "row " << r << ", sample " << j;
    }
  }
}

TEST(GearHead, LabelsTakeTheGearOfTheirSpeedBeyondTheDeadBand) {
  EXPECT_EQ(gear_of(0.16, kBand), GearClass::kForward);
  EXPECT_EQ(gear_of(0.15, kBand), GearClass::kStand);
  EXPECT_EQ(gear_of(-0.15, kBand), GearClass::kStand);
  EXPECT_EQ(gear_of(-0.16, kBand), GearClass::kReverse);
}

TEST(GearHead, EachGearDrivesItsOwnRows) {
  // logits, steer (fwd, stand, rev), speed (fwd, rev)
  const double out[kGearHeadOutputs] = {0.0, 0.0, 0.0, 0.2, -0.4, 0.9, 0.5, 0.01};
  double a[2];
  gear_action(out, GearClass::kForward, kBand, static_cast<const double*>(nullptr), a);
  EXPECT_DOUBLE_EQ(a[0], 0.2);
  EXPECT_DOUBLE_EQ(a[1], 0.5);
  gear_action(out, GearClass::kStand, kBand, static_cast<const double*>(nullptr), a);
  EXPECT_DOUBLE_EQ(a[0], -0.4);
  EXPECT_DOUBLE_EQ(a[1], 0.0);
  // A moving gear never commands a speed inside the dead band.
  gear_action(out, GearClass::kReverse, kBand, static_cast<const double*>(nullptr), a);
  EXPECT_DOUBLE_EQ(a[0], 0.9);
  EXPECT_DOUBLE_EQ(a[1], -gear_min_speed(kBand));
  EXPECT_GT(gear_min_speed(kBand), kBand);
  const double noise[2] = {0.5, 1.0};
  gear_action(out, GearClass::kForward, kBand, noise, a);
  EXPECT_DOUBLE_EQ(a[0], 0.7);
  EXPECT_DOUBLE_EQ(a[1], 1.0);  // clamped to the action box
}

// One observation, labelled forwards 60 % and backwards 40 % of the time
// (a teacher's two routes from one standing pose); another labelled stand.
Ppo clone(ActorHead head, std::vector<float>* obs, std::vector<float>* actions) {
  for (int i = 0; i < 100; ++i) {
    const bool forward = i % 5 < 3;
    obs->push_back(0.0f);
    actions->insert(actions->end(), {forward ? 0.5f : -0.5f, forward ? 0.6f : -0.6f});
    obs->push_back(1.0f);
    actions->insert(actions->end(), {0.3f, 0.0f});
  }
  PpoConfig c;
  c.hidden_units = 16;
  c.minibatch_size = 50;
  c.normalize_observations = false;
  c.actor_head = head;
  c.gear_stand_below = kBand;
  Ppo ppo(c, 1, 2, 7);
  ppo.behaviour_clone(obs->data(), actions->data(), 200, 300, 3e-3);
  return ppo;
}

TEST(GearHead, ClonedOnTwoModesItDrivesTheCommonerWhereTheMeanStands) {
  std::vector<float> obs, actions;
  Ppo gear = clone(ActorHead::kGear, &obs, &actions);
  float a[2];
  const float standing = 0.0f, other = 1.0f;
  gear.act_deterministic(&standing, 1, a);
  EXPECT_NEAR(a[0], 0.5f, 0.05f);
  EXPECT_NEAR(a[1], 0.6f, 0.05f);
  EXPECT_GT(gear.last_gear_stats().accuracy, 0.75);  // 0.8 is the best any classifier can do here
  gear.act_deterministic(&other, 1, a);
  EXPECT_NEAR(a[0], 0.3f, 0.05f);
  EXPECT_FLOAT_EQ(a[1], 0.0f);

  std::vector<float> obs2, actions2;
  Ppo mean = clone(ActorHead::kGaussian, &obs2, &actions2);
  mean.act_deterministic(&standing, 1, a);
  EXPECT_NEAR(a[1], 0.12f, 0.05f);  // 0.6 * 0.6 - 0.6 * 0.4: inside the dead band, the car stands
  EXPECT_LT(std::abs(a[1]), kBand);
}

TEST(GearHead, SampledActionsFollowTheGearProbabilities) {
  std::vector<float> obs, actions;
  Ppo gear = clone(ActorHead::kGear, &obs, &actions);
  gear.set_log_std(-5.0);
  Rng rng(11);
  int forwards = 0;
  const int n = 2000;
  const float standing = 0.0f;
  for (int i = 0; i < n; ++i) {
    float a[2];
    gear.act_sampled(&standing, 1, rng, a);
    forwards += a[1] > 0.0f ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(forwards) / n, 0.6, 0.06);
}

TEST(GearHead, NeedsTwoActions) {
  PpoConfig c;
  c.actor_head = ActorHead::kGear;
  EXPECT_THROW(Ppo(c, 3, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace parkrl
