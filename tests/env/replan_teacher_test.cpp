// The replan teacher: its label is a function of the car's state (the same
// action whatever the episode's history), it drives the ODE car into the
// slot through the env's own actions, it labels only the decisions it plans
// at, and at a standstill schedule it plans only where the car stands. The
// `slot` observation puts the target's corners and the last stop in the car
// frame.
#include "env/replan_teacher.h"

#include <gtest/gtest.h>

#include <cmath>

#include "env/observation.h"
#include "support/spec_env.h"

namespace parkrl {
namespace {

std::unique_ptr<ParkingEnv> slot_env(const std::string& spec_file, int max_steps, uint64_t seed) {
  return test::spec_env(ObservationKind::kSlot, spec_file, max_steps, seed);
}

TEST(ReplanTeacher, ItsLabelDependsOnTheStateNotOnTheHistory) {
  auto env = slot_env("scenarios/bay_normal.yaml", 300, 5);
  std::vector<float> obs(env->spec().observation_size), a(2), fresh(2);
  env->reset(obs.data());
  ReplanTeacher driver(ReplanTeacherConfig{});
  driver.begin(*env);
  for (int t = 0; t < 40; ++t) {
    ASSERT_TRUE(driver.act(*env, a.data())) << "a path from every state on the way, step " << t;
    const StepResult r = env->step(a.data(), obs.data());
    ASSERT_FALSE(r.terminated || r.truncated);
  }
  // A teacher that has seen nothing of this episode labels the state alike.
  ReplanTeacher newcomer(ReplanTeacherConfig{});
  newcomer.begin(*env);
  ASSERT_TRUE(newcomer.act(*env, fresh.data()));
  ASSERT_TRUE(driver.act(*env, a.data()));
  EXPECT_EQ(a, fresh);
  EXPECT_EQ(driver.plans(), 41);
  EXPECT_EQ(newcomer.plans(), 1);
}

TEST(ReplanTeacher, ParksInTheEnvAndLabelsOnlyWhereItPlans) {
  auto env = slot_env("scenarios/bay_easy.yaml", 400, 2);
  ReplanTeacherConfig cfg;
  cfg.replan_every = 3;
  ReplanTeacher teacher(cfg);
  std::vector<float> obs(env->spec().observation_size), label(2), a(2);
  int parked = 0;
  for (int episode = 0; episode < 2; ++episode) {
    env->reset(obs.data());
    teacher.begin(*env);
    StepResult r;
    int decisions = 0, labels = 0;
    while (!r.terminated && !r.truncated) {
      labels += teacher.act(*env, label.data()) ? 1 : 0;
      teacher.drive(*env, label.data(), a.data());  // the teacher drives its own plan
      ++decisions;
      r = env->step(a.data(), obs.data());
    }
    parked += r.info.parked ? 1 : 0;
    EXPECT_EQ(labels, (decisions + 2) / 3) << "a label every third decision";
    EXPECT_EQ(teacher.plans(), labels);
    EXPECT_EQ(teacher.failed_plans(), 0);
  }
  EXPECT_EQ(parked, 2) << "an empty lot, from the lane";
}

// The standstill schedule: plans only where the car stands, labels every
// decision, drives as it labels; the env remembers where the car stood.
TEST(ReplanTeacher, AtStandstillPlansWhereTheCarStandsAndParks) {
  auto env = slot_env("scenarios/bay_easy.yaml", 600, 4);
  ReplanTeacherConfig cfg;
  cfg.at_standstill = true;
  ReplanTeacher teacher(cfg);
  std::vector<float> obs(env->spec().observation_size), label(2), a(2);
  env->reset(obs.data());
  teacher.begin(*env);
  StepResult r;
  int decisions = 0, standing = 0;
  while (!r.terminated && !r.truncated) {
    const bool stands = std::abs(env->world().state().speed_m_s) < env->config().standstill_m_s;
    standing += stands ? 1 : 0;
    if (stands) {
      EXPECT_EQ(env->last_stop_pose().x_m, env->world().state().pose.x_m) << "the memory is the standing car";
    }
    ASSERT_TRUE(teacher.act(*env, label.data())) << "every decision is a label";
    teacher.drive(*env, label.data(), a.data());
    EXPECT_EQ(a, label);
    ++decisions;
    r = env->step(a.data(), obs.data());
  }
  EXPECT_TRUE(r.info.parked);
  EXPECT_EQ(teacher.plans(), standing);
  EXPECT_LT(teacher.plans(), decisions / 4) << "it commits to a plan while the car moves";
}

TEST(SlotObservation, PutsTheSlotCornersInTheCarFrame) {
  EXPECT_EQ(observation_size(ObservationKind::kSlot, 120, 2), observation_size(ObservationKind::kEgo, 120, 2) + 12);
  std::vector<float> lo, hi;
  observation_bounds(ObservationKind::kSlot, 10, 2, 20.0, &lo, &hi);
  ASSERT_EQ(lo.size(), 30u);
  // The car at (1, 2) heading +y; the slot 5 x 2.5 m centred 4 m ahead of
  // it, its axis along the car's.
  VehicleState state;
  state.pose = {1.0, 2.0, kPi / 2};
  ScenarioTarget target;
  target.box = OrientedBox{Vec2(1.0, 6.0), kPi / 2, 5.0, 2.5};
  target.goal_headings_rad = {kPi / 2};
  Scan scan;
  scan.max_range_m = 10.0;
  scan.range_m.assign(10, 10.0);
  const VehicleParams car;
  const EnvConfig cfg;
  const double previous[2] = {0.0, 0.0};
  const Pose2 last_stop{3.0, 2.0, 0.0};  // 2 m to the car's right, facing +x: 90 degrees to its right
  std::vector<float> out(30);
  build_observation(ObservationKind::kSlot, ObservationInput{&state, &target, &scan, &car, &cfg, previous, 2, &last_stop},
                    out.data());
  // Front-left, rear-left, rear-right, front-right of the slot, / 10 m;
  // then the last stop: x, y / 10 m, cos and sin of its relative heading.
  const float expected[12] = {0.65f, 0.125f, 0.15f, 0.125f, 0.15f, -0.125f, 0.65f, -0.125f, 0.0f, -0.2f, 0.0f, -1.0f};
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(out[18 + k], expected[k], 1e-6) << "slot feature " << k;
  EXPECT_NEAR(out[0], 4.0 / cfg.max_target_distance_m, 1e-6) << "the ego part stays first";
}

}  // namespace
}  // namespace parkrl
