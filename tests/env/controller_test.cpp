// The controller interface and its one rollout loop: rollout tells the
// controller of the episode once, asks it once per decision with the env's
// latest observation, and stops where the env ends the episode; the built-in controllers come by
// their `parkrl drive` names, and an unknown name is refused with the list.
#include "env/controller.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "env/builtin_controllers.h"
#include "support/spec_env.h"

namespace parkrl {
namespace {

// Stands still and counts what it is told; checks that the observation it
// is given is the one the env last returned.
class CountingController : public Controller {
 public:
  explicit CountingController(const std::vector<float>* env_obs) : env_obs_(env_obs) {}
  void reset(const ParkingEnv&) override { ++resets; }
  void act(const ParkingEnv& env, const float* observation, float* action) override {
    ++acts;
    same_observation = same_observation && std::equal(env_obs_->begin(), env_obs_->end(), observation);
    std::fill(action, action + env.spec().action_size, 0.0f);
  }
  int resets = 0;
  int acts = 0;
  bool same_observation = true;

 private:
  const std::vector<float>* env_obs_;
};

TEST(Rollout, AsksOncePerDecisionWithTheLatestObservationUntilTheEpisodeEnds) {
  auto env = test::spec_env(ObservationKind::kEgo, "scenarios/bay_easy.yaml", 25, 3);
  std::vector<float> obs(env->spec().observation_size);
  CountingController standing(&obs);
  for (int episode = 0; episode < 2; ++episode) {
    env->reset(obs.data());
    const StepResult r = rollout(*env, standing, obs.data());
    EXPECT_TRUE(r.truncated) << "a standing car times out";
    EXPECT_EQ(r.info.episode_length, 25);
  }
  EXPECT_EQ(standing.resets, 2);
  EXPECT_EQ(standing.acts, 50);
  EXPECT_TRUE(standing.same_observation);
}

TEST(BuiltinControllers, ComeByNameAndSayWhetherTheyPlan) {
  const BuiltinControllerOptions options;
  for (const char* name : {"scripted", "random"}) EXPECT_FALSE(make_builtin_controller(name, options)->plans()) << name;
  for (const char* name : {"planner", "guide", "replan", "standstill"}) {
    EXPECT_TRUE(make_builtin_controller(name, options)->plans()) << name;
  }
  EXPECT_EQ(test::message_of([&] { make_builtin_controller("astar", options); }),
            "--controller: unknown controller 'astar' (known: scripted, planner, guide, replan, standstill, random)");
}

TEST(BuiltinControllers, RandomActionsAreSeededAndWithinTheBounds) {
  auto env = test::spec_env(ObservationKind::kEgo, "scenarios/bay_easy.yaml", 50, 3);
  std::vector<float> obs(env->spec().observation_size), a(2), b(2);
  env->reset(obs.data());
  BuiltinControllerOptions options;
  options.seed = 11;
  auto first = make_builtin_controller("random", options);
  auto second = make_builtin_controller("random", options);
  bool varies = false;
  std::vector<float> previous(2, 0.0f);
  for (int t = 0; t < 20; ++t) {
    first->act(*env, obs.data(), a.data());
    second->act(*env, obs.data(), b.data());
    EXPECT_EQ(a, b);
    for (float v : a) EXPECT_TRUE(v >= -1.0f && v <= 1.0f) << v;
    varies = varies || a != previous;
    previous = a;
  }
  EXPECT_TRUE(varies);
}

TEST(BuiltinControllers, TheGuideNeedsTheGuidedObservation) {
  auto env = test::spec_env(ObservationKind::kEgo, "scenarios/bay_easy.yaml", 50, 3);
  std::vector<float> obs(env->spec().observation_size);
  env->reset(obs.data());
  auto guide = make_builtin_controller("guide", {});
  EXPECT_EQ(test::message_of([&] { guide->reset(*env); }),
            "the guide controller needs the env's route guide (observation 'guided')");
}

}  // namespace
}  // namespace parkrl
