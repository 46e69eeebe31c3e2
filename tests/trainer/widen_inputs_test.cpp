// Widening a warm start onto more inputs: the columns map each input of the
// wider observation to the checkpoint's (or -1), the PPO tensors gain zero
// weights for the new inputs, and an input the run would drop is refused.
#include "trainer/widen_inputs.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <vector>

#include "env/pose_history.h"
#include "test_paths.h"

namespace parkrl {
namespace {

EnvConfig env_with(bool velocities, std::vector<int> history) {
  EnvConfig e;
  e.ray_velocities = velocities;
  e.pose_history_steps = std::move(history);
  return e;
}

std::vector<int> iota_columns(int from, int n) {
  std::vector<int> c;
  for (int i = 0; i < n; ++i) c.push_back(from + i);
  return c;
}

TEST(WidenInputs, MapsTheCommonInputsAndLeavesTheNewOnesOut) {
  constexpr int kHist = kPoseHistoryFeatures;
  // 10 inputs of the layout's own; then 3 ray velocities and one pose.
  std::vector<int> want = iota_columns(0, 10);
  want.insert(want.end(), 3 + kHist, -1);
  EXPECT_EQ(widened_input_columns(env_with(false, {}), 10, env_with(true, {5}), 10 + 3 + kHist, "x"), want);
  // Poses 5 and 20 back kept in their places around a new 10.
  want = iota_columns(0, 10);
  for (int c : iota_columns(10, kHist)) want.push_back(c);
  want.insert(want.end(), kHist, -1);
  for (int c : iota_columns(10 + kHist, kHist)) want.push_back(c);
  EXPECT_EQ(widened_input_columns(env_with(false, {5, 20}), 10 + 2 * kHist, env_with(false, {5, 10, 20}),
                                  10 + 3 * kHist, "x"),
            want);
  EXPECT_TRUE(widens_inputs(env_with(false, {}), env_with(false, {5}), "x"));
  EXPECT_FALSE(widens_inputs(env_with(true, {5}), env_with(true, {5}), "x"));
}

TEST(WidenInputs, RefusesADroppedInputAndSizesThatDoNotAddUp) {
  EXPECT_EQ(test::message_of([] { widens_inputs(env_with(true, {}), env_with(false, {5}), "ckpt/state.json"); }),
            "ckpt/state.json: init_from observes env.ray_velocities, which this run's env drops");
  EXPECT_EQ(test::message_of([] { widens_inputs(env_with(false, {5, 20}), env_with(false, {5}), "ckpt/state.json"); }),
            "ckpt/state.json: init_from observes env.pose_history_steps entry 20, which this run's env drops");
  EXPECT_EQ(test::message_of([] {
              widened_input_columns(env_with(false, {}), 10, env_with(false, {5}), 12, "ckpt/state.json");
            }),
            "ckpt/state.json: init_from's 10 inputs do not widen to this run's 12 by its ray velocities and pose "
            "history");
}

TEST(WidenInputs, GivesTheNewInputsZeroWeightsAndRestartsAdam) {
  // A PPO checkpoint of 2 inputs, 3 hidden units in either net.
  TensorMap t;
  const std::vector<float> w = {1, 2, 3, 4, 5, 6};  // [3, 2]
  t["actor.0.weight"] = Tensor::f32({3, 2}, w.data());
  t["critic.0.weight"] = Tensor::f32({3, 2}, w.data());
  const std::vector<double> mean = {0.5, -0.5}, var = {2.0, 3.0};
  t["obs_stats.mean"] = Tensor::f64({2}, mean.data());
  t["obs_stats.var"] = Tensor::f64({2}, var.data());
  const std::vector<float> adam(40, 0.25f);
  t["adam.m"] = Tensor::f32({40}, adam.data());
  t["adam.v"] = Tensor::f32({40}, adam.data());
  std::string state = R"({"adam_t": 1234, "obs_count": 5000000})";
  // A map past the checkpoint's 2 inputs (a state.json whose
  // observation_size disagrees with its tensors) is refused, not read.
  TensorMap bad = t;
  EXPECT_EQ(test::message_of([&] { widen_ppo_inputs({0, -1, 2}, &bad, &state, "x"); }),
            "x: observation_size does not match tensor 'actor.0.weight', which takes 2 inputs");
  widen_ppo_inputs({0, -1, 1}, &t, &state, "x");
  EXPECT_EQ(t.at("actor.0.weight").shape, (std::vector<int64_t>{3, 3}));
  EXPECT_EQ(t.at("actor.0.weight").as_f32(), (std::vector<float>{1, 0, 2, 3, 0, 4, 5, 0, 6}));
  EXPECT_EQ(t.at("critic.0.weight").as_f32(), (std::vector<float>{1, 0, 2, 3, 0, 4, 5, 0, 6}));
  EXPECT_EQ(t.at("obs_stats.mean").as_f64(), (std::vector<double>{0.5, 0.0, -0.5}));
  EXPECT_EQ(t.at("obs_stats.var").as_f64(), (std::vector<double>{2.0, 1.0, 3.0}));
  EXPECT_EQ(t.at("adam.m").as_f32(), std::vector<float>(46, 0.0f));  // 6 more weights
  EXPECT_EQ(t.at("adam.v").elements(), 46);
  const nlohmann::json j = nlohmann::json::parse(state);
  EXPECT_EQ(j.at("adam_t"), 0);
  EXPECT_EQ(j.at("obs_count"), 5000000);  // the old inputs' statistics stay as measured
}

}  // namespace
}  // namespace parkrl
