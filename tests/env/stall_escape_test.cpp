// The stall escape: it leaves a controller alone while the car moves, adds
// noise within the action bounds for escape_steps decisions once the car
// has stayed on one spot for window_steps, and draws that noise from the
// episode's scenario seed.
#include "env/stall_escape.h"

#include <gtest/gtest.h>

#include <vector>

#include "support/spec_env.h"

namespace parkrl {
namespace {

// The same action at every decision.
class Constant : public Controller {
 public:
  explicit Constant(std::vector<float> action) : action_(std::move(action)) {}
  void reset(const ParkingEnv&) override {}
  void act(const ParkingEnv&, const float*, float* action) override { std::copy(action_.begin(), action_.end(), action); }

 private:
  std::vector<float> action_;
};

StallEscapeConfig small_escape() {
  StallEscapeConfig c;
  c.enabled = true;
  c.window_steps = 10;
  c.escape_steps = 4;
  return c;
}

// The actions of `decisions` steps of one episode of bay_easy (the env's seed
// decides the scenario).
std::vector<std::vector<float>> actions_of(Controller& inner, const StallEscapeConfig& cfg, int decisions,
                                           uint64_t env_seed, int* escapes = nullptr) {
  auto env = test::spec_env(ObservationKind::kEgo, "scenarios/bay_easy.yaml", decisions + 1, env_seed);
  std::vector<float> obs(env->spec().observation_size);
  env->reset(obs.data());
  StallEscape escape(inner, cfg);
  escape.reset(*env);
  std::vector<std::vector<float>> out;
  for (int t = 0; t < decisions; ++t) {
    std::vector<float> a(env->spec().action_size);
    escape.act(*env, obs.data(), a.data());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_GE(a[k], env->spec().action_low[k]);
      EXPECT_LE(a[k], env->spec().action_high[k]);
    }
    out.push_back(a);
    if (env->step(a.data(), obs.data()).terminated) break;
  }
  if (escapes) *escapes = escape.escapes();
  return out;
}

TEST(StallEscape, AddsNoiseForItsStepsOnceTheCarHasStoodForTheWindow) {
  Constant standing({0.0f, 0.0f});  // a speed inside the deadband: the brake
  int escapes = 0;
  const auto a = actions_of(standing, small_escape(), 20, 3, &escapes);
  ASSERT_EQ(a.size(), 20u);
  // Decisions 0-9 fill the window; at decision 10 the car has stood for all
  // of it, and decisions 10-13 carry noise; the next window starts at 14.
  for (int t = 0; t < 10; ++t) EXPECT_EQ(a[t], (std::vector<float>{0.0f, 0.0f})) << t;
  for (int t = 10; t < 14; ++t) EXPECT_NE(a[t], (std::vector<float>{0.0f, 0.0f})) << t;
  for (int t = 14; t < 20; ++t) EXPECT_EQ(a[t], (std::vector<float>{0.0f, 0.0f})) << t;
  EXPECT_EQ(escapes, 1);
}

TEST(StallEscape, LeavesADrivingCarAlone) {
  Constant driving({0.0f, 0.4f});  // straight on at 1 m/s along the aisle
  int escapes = 0;
  const auto a = actions_of(driving, small_escape(), 40, 3, &escapes);
  EXPECT_EQ(escapes, 0);
  for (const auto& action : a) EXPECT_EQ(action, (std::vector<float>{0.0f, 0.4f}));
}

TEST(StallEscape, DrawsItsNoiseFromTheEpisodesScenarioSeed) {
  Constant standing({0.0f, 0.0f});
  const auto first = actions_of(standing, small_escape(), 14, 3);
  const auto again = actions_of(standing, small_escape(), 14, 3);
  const auto other = actions_of(standing, small_escape(), 14, 4);
  EXPECT_EQ(first, again);
  EXPECT_NE(first[10], other[10]);
}

}  // namespace
}  // namespace parkrl
