// The task is solvable with these dynamics: the scripted driver parks in the
// paper's scene (both control modes) and in the easy bay scene.
#include "env/scripted_driver.h"

#include <gtest/gtest.h>

#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

// Drives `episodes` episodes; returns how many ended in success.
int scripted_successes(const EnvConfig& cfg, const std::string& spec_file, int episodes, bool expect_parked) {
  auto sampler = std::make_shared<GeneratorSampler>(
      std::make_shared<const ScenarioGenerator>(load_scenario_spec(test::source_path(spec_file))));
  ParkingEnv env(cfg, sampler, 42);
  ScriptedDriver driver;
  std::vector<float> obs(env.spec().observation_size);
  int successes = 0;
  for (int ep = 0; ep < episodes; ++ep) {
    env.reset(obs.data());
    const StepResult r = rollout(env, driver, obs.data());
    successes += r.info.success;
    if (expect_parked) {
      EXPECT_TRUE(r.info.parked) << spec_file << " episode " << ep;
      EXPECT_LT(r.info.heading_error_deg, 5.0);
    }
  }
  return successes;
}

TEST(ScriptedDriverTest, ParksInTheRarlapSceneWithTheFullControls) {
  EXPECT_EQ(scripted_successes(EnvConfig{}, "scenarios/rarlap.yaml", 2, true), 2);
}

TEST(ScriptedDriverTest, ReachesThePapersTriggerWithSteeringOnly) {
  EXPECT_EQ(scripted_successes(rarlap_env_config(RewardKind::kMar), "scenarios/rarlap.yaml", 2, false), 2);
}

TEST(ScriptedDriverTest, ParksInTheEasyBayScene) {
  EXPECT_EQ(scripted_successes(EnvConfig{}, "scenarios/bay_easy.yaml", 10, true), 10);
}

}  // namespace
}  // namespace parkrl
