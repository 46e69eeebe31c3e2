// Scenarios made ahead of their resets (ParkingEnv::prepare_next_episode,
// VecEnv's prefetch) give the episodes that plain resets give.
#include "env/episode_prefetch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <thread>
#include <vector>

#include "core/rng.h"
#include "env/vec_env.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

std::shared_ptr<const ScenarioGenerator> generator_for(const std::string& spec_file) {
  return std::make_shared<const ScenarioGenerator>(load_scenario_spec(test::source_path(spec_file)));
}

std::vector<float> reset_obs(ParkingEnv& env) {
  std::vector<float> obs(env.spec().observation_size);
  env.reset(obs.data());
  return obs;
}

TEST(EpisodePrefetchTest, AScenarioMadeAheadIsTheOneAResetMakes) {
  auto sampler = std::make_shared<GeneratorSampler>(generator_for("scenarios/bay.yaml"));
  ParkingEnv ahead(EnvConfig{}, sampler, 7), plain(EnvConfig{}, sampler, 7);
  for (int episode = 0; episode < 3; ++episode) {
    const auto before = ahead.rng_state();
    ahead.prepare_next_episode();
    ahead.prepare_next_episode();  // the second call finds it drawn
    EXPECT_EQ(ahead.rng_state(), before);  // a checkpoint sees the state before the draw
    EXPECT_EQ(reset_obs(ahead), reset_obs(plain));
    EXPECT_EQ(ahead.world().scenario().start.x_m, plain.world().scenario().start.x_m);
    EXPECT_EQ(ahead.rng_state(), plain.rng_state());
  }
}

// The sampler sends the seed elsewhere after the scenario was made: the
// reset makes it again, from the seed already drawn.
TEST(EpisodePrefetchTest, AResetRemakesAScenarioTheSamplerNoLongerChooses) {
  auto sampler_a = std::make_shared<GeneratorSampler>(generator_for("scenarios/bay.yaml"));
  auto sampler_b = std::make_shared<GeneratorSampler>(generator_for("scenarios/bay.yaml"));
  ParkingEnv ahead(EnvConfig{}, sampler_a, 7), plain(EnvConfig{}, sampler_b, 7);
  ahead.prepare_next_episode();
  sampler_a->set_generator(generator_for("scenarios/parallel.yaml"));
  sampler_b->set_generator(generator_for("scenarios/parallel.yaml"));
  EXPECT_EQ(reset_obs(ahead), reset_obs(plain));
  EXPECT_EQ(ahead.world().scenario().spec_name, plain.world().scenario().spec_name);
  EXPECT_EQ(ahead.world().scenario().target.box.centre_m.x(), plain.world().scenario().target.box.centre_m.x());
}

// Restoring the RNG (a resumed run) drops what was made ahead.
TEST(EpisodePrefetchTest, SettingTheRngDropsTheScenarioMadeAhead) {
  auto sampler = std::make_shared<GeneratorSampler>(generator_for("scenarios/bay.yaml"));
  ParkingEnv ahead(EnvConfig{}, sampler, 7), plain(EnvConfig{}, sampler, 7);
  const auto restored = Rng::stream(99, 3).state();
  ahead.prepare_next_episode();
  ahead.set_rng_state(restored);
  plain.set_rng_state(restored);
  EXPECT_EQ(reset_obs(ahead), reset_obs(plain));
}

// A sampler whose draws of one seed wait until released: a scenario still
// being made on another thread when its reset comes.
class HeldSampler : public GeneratorSampler {
 public:
  using GeneratorSampler::GeneratorSampler;
  Scenario draw(int64_t choice, uint64_t seed) const override {
    if (seed == held_seed) {
      entered.set_value();
      release.wait();
    }
    return GeneratorSampler::draw(choice, seed);
  }
  std::atomic<uint64_t> held_seed{0};
  mutable std::promise<void> entered;
  std::shared_future<void> release;
};

TEST(EpisodePrefetchTest, AResetDoesNotWaitForAScenarioStillBeingMade) {
  auto sampler = std::make_shared<HeldSampler>(generator_for("scenarios/bay.yaml"));
  auto plain_sampler = std::make_shared<GeneratorSampler>(generator_for("scenarios/bay.yaml"));
  ParkingEnv ahead(EnvConfig{}, sampler, 7), plain(EnvConfig{}, plain_sampler, 7);
  Rng next;
  next.set_state(ahead.rng_state());
  sampler->held_seed = next.next_u64();  // the next episode's seed
  std::promise<void> release;
  sampler->release = release.get_future().share();
  std::thread maker([&] { ahead.prepare_next_episode(); });
  sampler->entered.get_future().wait();
  sampler->held_seed = 0;  // the reset's own draw of the seed goes through
  EXPECT_EQ(reset_obs(ahead), reset_obs(plain));  // made by the reset, not waited for
  release.set_value();
  maker.join();  // its late scenario is dropped: the next reset draws the next seed
  EXPECT_EQ(reset_obs(ahead), reset_obs(plain));
  EXPECT_EQ(ahead.rng_state(), plain.rng_state());
}

// Short episodes on two threads, the background thread making the next
// scenarios while the sampler changes twice: the same trace as without.
std::vector<float> vec_trace(bool prefetch) {
  EnvConfig cfg;
  cfg.max_steps = 6;
  auto sampler = std::make_shared<GeneratorSampler>(generator_for("scenarios/bay.yaml"));
  VecEnv vec(cfg, sampler, 6, 21, 2);
  vec.set_prefetch(prefetch);
  vec.reset();
  const int n = vec.num_envs();
  std::vector<float> actions(n * vec.spec().action_size);
  std::vector<float> trace;
  Rng rng(3);
  for (int step = 0; step < 60; ++step) {
    if (step == 20) sampler->set_generator(generator_for("scenarios/parallel.yaml"));
    if (step == 40) sampler->set_generator(generator_for("scenarios/bay_complex.yaml"));
    for (float& a : actions) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    vec.step(actions.data());
    trace.insert(trace.end(), vec.observations(), vec.observations() + n * vec.spec().observation_size);
    trace.insert(trace.end(), vec.rewards(), vec.rewards() + n);
  }
  return trace;
}

TEST(EpisodePrefetchTest, AVecEnvWithPrefetchStepsAsOneWithout) {
  const std::vector<float> with = vec_trace(true);
  EXPECT_TRUE(with == vec_trace(false));
  EXPECT_TRUE(with == vec_trace(true));
}

}  // namespace
}  // namespace parkrl
