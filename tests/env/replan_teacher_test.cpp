// The replan teacher: its label is a function of the car's state (the same
// action whatever the episode's history), it drives the ODE car into the
// slot through the env's own actions, it labels only the decisions it plans
// at, and at a standstill schedule it plans only where the car stands.
#include "env/replan_teacher.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace parkrl
