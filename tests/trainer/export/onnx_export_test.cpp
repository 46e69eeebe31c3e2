// The ONNX export against a real ONNX runtime (OpenCV's dnn module reads
// the models): on 1,000 observations each, the shipped parkers, a trained
// SAC checkpoint and a trained swish PPO checkpoint give the trainer's
// deterministic actions to 1e-5.
#include "trainer/export/onnx_export.h"

#include <gtest/gtest.h>

#include <opencv2/dnn.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "env/parking_env.h"
#include "plan/checked_generator.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"
#include "trainer/agent.h"
#include "trainer/train_config.h"
#include "trainer/trainer.h"

namespace parkrl {
namespace {

using test::source_path;

constexpr int kRows = 1000;

// The ONNX model's actions for rows of observations.
std::vector<float> onnx_actions(const std::string& model, const std::vector<float>& obs, int rows, int obs_size) {
  cv::dnn::Net net = cv::dnn::readNetFromONNX(model.data(), model.size());
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  cv::Mat input(rows, obs_size, CV_32F, const_cast<float*>(obs.data()));
  net.setInput(input, kOnnxInput);
  const cv::Mat out = net.forward(kOnnxOutput);
  return std::vector<float>(out.ptr<float>(), out.ptr<float>() + out.total());
}

// Observations a policy meets on `spec_file`: its own deterministic
// actions, the steering flipped every third step so that the car also
// leaves its path.
std::vector<float> driven_observations(LoadedPolicy& p, const std::string& spec_file, int rows) {
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(spec_file)));
  ParkingEnv env(p.config.env, sampler, 3);
  const size_t o = static_cast<size_t>(p.observation_size);
  std::vector<float> obs(static_cast<size_t>(rows) * o);
  std::vector<float> action(p.action_size);
  env.reset(obs.data());
  for (int r = 1; r < rows; ++r) {
    p.agent->act_deterministic(obs.data() + (r - 1) * o, 1, action.data());
    if (r % 3 == 0) action[0] = -action[0];
    const StepResult s = env.step(action.data(), obs.data() + r * o);
    if (s.terminated || s.truncated) env.reset(obs.data() + r * o);
  }
  return obs;
}

void expect_same_actions(LoadedPolicy& p, const std::vector<float>& obs, int rows, float tolerance) {
  std::vector<float> want(static_cast<size_t>(rows) * p.action_size);
  p.agent->act_deterministic(obs.data(), rows, want.data());
  const std::vector<float> got = onnx_actions(onnx_model_bytes(p), obs, rows, p.observation_size);
  ASSERT_EQ(got.size(), want.size());
  float worst = 0.0f;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(got[i], want[i], tolerance) << "element " << i;
    worst = std::max(worst, std::abs(got[i] - want[i]));
  }
  std::printf("max |onnx - trainer| = %.3g over %zu actions\n", static_cast<double>(worst), want.size());
}

// A checkpoint of a short run (the paper's scene, 512 steps) of `algo`
// with extra `ppo` keys, read back as `parkrl eval` reads one.
LoadedPolicy trained_policy(const std::string& algo, const std::string& ppo_keys, const std::string& name) {
  const std::string text =
      "name: onnx\nalgo: " + algo + "\nscenario: " + source_path("scenarios/rarlap.yaml") +
      "\nenv: {control: rarlap, observation: rarlap, reward: mar, max_steps: 50}"
      "\nppo: {buffer_size: 64, minibatch_size: 32, epochs: 2, hidden_units: 16" + ppo_keys + "}"
      "\nsac: {batch_size: 32, buffer_size: 2000, learning_starts: 64, hidden_units: 16}"
      "\nenvs: 4\nthreads: 1\nseed: 3\ntotal_steps: 512\ncheckpoint_every_steps: 512\nlog_every_steps: 512\n";
  TrainOptions opt;
  opt.out_dir = test::temp_dir("onnx_" + name) / "run";
  opt.config_text = text;
  std::ostringstream quiet;
  opt.console = &quiet;
  train(parse_train_config(text, source_path("scenarios/runs/onnx.yaml")), opt);
  return load_policy(opt.out_dir);
}

TEST(OnnxExportTest, TheShippedPlannerFreeParkerOnItsTier) {
  LoadedPolicy p = load_policy(source_path("models/planner_free"));
  ASSERT_TRUE(p.config.ppo.normalize_observations);
  // Normalised inputs differ in the last float bit (double there, float
  // here), and a tanh network passes that on at about the same size.
  expect_same_actions(p, driven_observations(p, source_path("scenarios/bay_normal.yaml"), kRows), kRows, 1e-5f);
}

TEST(OnnxExportTest, TheShippedGuidedParkerOnItsTier) {
  LoadedPolicy p = load_policy(source_path("models/guided_parker"));
  expect_same_actions(p, driven_observations(p, source_path("scenarios/bay_normal.yaml"), kRows), kRows, 1e-5f);
}

TEST(OnnxExportTest, ATrainedSacCheckpointTanhOfTheMeanAndReluLayers) {
  LoadedPolicy p = trained_policy("sac", "", "sac");
  expect_same_actions(p, driven_observations(p, source_path("scenarios/rarlap.yaml"), kRows), kRows, 1e-5f);
}

TEST(OnnxExportTest, ATrainedPpoCheckpointWithSwishLayersAndActionClip) {
  LoadedPolicy p = trained_policy("ppo", ", activation: swish, action_clip: 0.5", "ppo");
  ASSERT_EQ(p.config.ppo.activation, Activation::kSwish);
  expect_same_actions(p, driven_observations(p, source_path("scenarios/rarlap.yaml"), kRows), kRows, 1e-5f);
}

TEST(OnnxExportTest, TheGearHeadIsRefusedAsBadInput) {
  TrainConfig cfg;
  cfg.ppo.actor_head = ActorHead::kGear;
  cfg.ppo.hidden_units = 8;
  LoadedPolicy p;
  p.run_dir = "gear";
  p.config = cfg;
  p.observation_size = 4;
  p.action_size = 2;
  p.agent = make_agent(cfg, 4, 2);
  EXPECT_NE(test::message_of([&] { onnx_model_bytes(p); }).find("gear head"), std::string::npos);
}

TEST(OnnxExportTest, AnUnwritablePathIsBadInputAndLeavesNothing) {
  LoadedPolicy p = load_policy(source_path("models/planner_free"));
  const std::filesystem::path dir = test::temp_dir("onnx_export");
  EXPECT_THROW(export_onnx(p, (dir / "no_such_folder" / "actor.onnx").string()), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "no_such_folder"));
  const std::string file = (dir / "actor.onnx").string();
  export_onnx(p, file);
  EXPECT_GT(std::filesystem::file_size(file), 100u * 1000u);  // 2 x 256 units of float32 weights
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace parkrl
