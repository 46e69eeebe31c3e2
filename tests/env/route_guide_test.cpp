// The `guided` observation: the planner's route in the env. Its layout and
// bounds, the route ahead starting at the car, the guide's expert parking
// the ODE car through the env's own actions, and the mode it needs.
#include "env/route_guide.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "plan/checked_generator.h"
#include "env/demonstrations.h"
#include "env/observation.h"
#include "env/parking_env.h"
#include "scenario/spec_yaml.h"
#include "support/spec_env.h"
#include "test_paths.h"

namespace parkrl {
namespace {

std::unique_ptr<ParkingEnv> guided_env(const std::string& spec_file, int max_steps, uint64_t seed) {
  return test::spec_env(ObservationKind::kGuided, spec_file, max_steps, seed);
}

void expect_within_bounds(const ParkingEnv& env, const std::vector<float>& obs, const std::string& where) {
  for (size_t k = 0; k < obs.size(); ++k) {
    ASSERT_GE(obs[k], env.spec().observation_low[k]) << where << " component " << k;
    ASSERT_LE(obs[k], env.spec().observation_high[k]) << where << " component " << k;
  }
}

TEST(GuidedObservation, IsTheEgoLayoutAndTheRoute) {
  EXPECT_EQ(observation_size(ObservationKind::kGuided, 10, 2), observation_size(ObservationKind::kEgo, 10, 2) + 30);
  EXPECT_EQ(kGuideFeatureCount, 30);
  std::vector<float> lo, hi;
  observation_bounds(ObservationKind::kGuided, 10, 2, 20.0, &lo, &hi);
  ASSERT_EQ(lo.size(), 48u);
  for (size_t k = 18; k < lo.size(); ++k) {
    EXPECT_EQ(lo[k], -1.0f);
    EXPECT_EQ(hi[k], 1.0f);
  }
}

// At the reset the route starts at the car (the rear axle, 0 m ahead, is
// where the car's rear axle is, heading the same), and 4.5 m ahead is
// further away than 1 m ahead.
TEST(GuidedObservation, TheRouteStartsAtTheCar) {
  auto env = guided_env("scenarios/bay_normal.yaml", 50, 3);
  std::vector<float> obs(env->spec().observation_size);
  env->reset(obs.data());
  ASSERT_NE(env->guide(), nullptr);
  ASSERT_TRUE(env->guide()->has_route()) << env->guide()->last_plan().why_not;
  const float* g = obs.data() + observation_size(ObservationKind::kEgo, 10, 2);
  EXPECT_EQ(g[0], 1.0f);                    // a route
  EXPECT_TRUE(g[1] == 1.0f || g[1] == -1.0f);  // a gear
  EXPECT_GT(g[4], 0.0f);                    // distance to the segment's end
  const float* p0 = g + 6;                  // x, y, cos, sin at 0 m ahead
  EXPECT_NEAR(p0[0] * 5.0, 0.0, 0.05);
  EXPECT_NEAR(p0[1] * 5.0, 0.0, 0.05);
  EXPECT_NEAR(p0[2], 1.0, 1e-3);
  const float* p1 = g + 6 + 2 * 4;          // 1 m ahead
  const float* p5 = g + 6 + 5 * 4;          // 4.5 m ahead
  EXPECT_GT(std::hypot(p5[0], p5[1]), std::hypot(p1[0], p1[1]));
  expect_within_bounds(*env, obs, "reset");
}

// The guide's expert drives the route through the env's actions and parks
// (strict criterion); every observation on the way is within its bounds.
TEST(GuidedObservation, TheGuidesExpertParksWithinTheBounds) {
  auto env = guided_env("scenarios/bay_normal.yaml", 600, 4);
  std::vector<float> obs(env->spec().observation_size), action(2);
  int parked = 0;
  for (int ep = 0; ep < 2; ++ep) {
    env->reset(obs.data());
    StepResult r;
    while (!r.terminated && !r.truncated) {
      ASSERT_TRUE(env->expert_action(action.data()));
      r = env->step(action.data(), obs.data());
      expect_within_bounds(*env, obs, "step " + std::to_string(r.info.episode_length));
    }
    parked += r.info.parked ? 1 : 0;
  }
  EXPECT_EQ(parked, 2);
}

// Demonstrations in a guided env come from its guide.
TEST(GuidedObservation, DemonstrationsComeFromTheGuide) {
  auto env = guided_env("scenarios/bay_easy.yaml", 600, 6);
  auto expert = make_expert(*env);
  Demonstrations d;
  collect_demonstrations(*env, *expert, 1, &d);
  EXPECT_EQ(d.kept, 1);
  EXPECT_EQ(d.observation_size, env->spec().observation_size);
  EXPECT_GT(d.rows(), 50);
}

TEST(GuidedObservation, NeedsTheFullControlMode) {
  EnvConfig cfg = rarlap_env_config(RewardKind::kMar);
  cfg.observation = ObservationKind::kGuided;
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(test::source_path("scenarios/bay_easy.yaml"))));
  EXPECT_THROW(ParkingEnv(cfg, sampler, 1), InputError);
}

}  // namespace
}  // namespace parkrl
