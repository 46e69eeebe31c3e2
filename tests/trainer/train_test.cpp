// The training loop end to end on the paper's scene, tiny: same seed ->
// same weights; resume == uninterrupted; configuration errors.
#include "trainer/trainer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "test_paths.h"
#include "scenario/spec_yaml.h"
#include "trainer/curriculum.h"
#include "trainer/evaluate.h"
#include "trainer/io/checkpoint.h"

namespace parkrl {
namespace {

namespace fs = std::filesystem;

std::string tiny_run_yaml(const std::string& algo, int threads = 2) {
  return "name: tiny\nalgo: " + algo +
         "\nscenario: " + test::source_path("scenarios/rarlap.yaml") +
         "\nenv: {control: rarlap, observation: rarlap, reward: mar, max_steps: 50, ray_collision_m: 0.2}"
         "\nppo: {buffer_size: 64, minibatch_size: 32, epochs: 2, hidden_units: 16, learning_rate: 1.0e-3,"
         " learning_rate_schedule: linear, clip: 0.3, clip_schedule: linear}"
         "\nsac: {batch_size: 32, buffer_size: 2000, learning_starts: 64, hidden_units: 16, steps_per_update: 2}"
         "\nenvs: 4\nthreads: " + std::to_string(threads) + "\nseed: 3\ntotal_steps: 512\ncheckpoint_every_steps: 256\nlog_every_steps: 128\n";
}

TrainResult run(const std::string& algo, const fs::path& dir, int64_t stop_after = 0, bool resume = false,
                int threads = 2) {
  const std::string text = tiny_run_yaml(algo, threads);
  TrainOptions opt;
  opt.out_dir = dir;
  opt.overwrite = !resume;
  opt.resume = resume;
  opt.stop_after_steps = stop_after;
  opt.config_text = text;
  return train(parse_train_config(text, test::source_path("scenarios/runs/tiny.yaml")), opt);
}

std::vector<uint8_t> weights_of(const fs::path& dir, const std::string& name) {
  return load_checkpoint(dir).tensors.at(name).bytes;
}

// A run folder path of this process's own, so that parallel ctest runs do not
// share it (the same name is the same folder within a test).
fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("parkrl_train_" + name + "_" + std::to_string(::getpid()));
}

TEST(TrainTest, SameSeedGivesIdenticalWeights) {
  run("ppo", temp("a"));
  run("ppo", temp("b"));
  EXPECT_EQ(weights_of(temp("a"), "actor.2.weight"), weights_of(temp("b"), "actor.2.weight"));
  EXPECT_EQ(weights_of(temp("a"), "critic.0.weight"), weights_of(temp("b"), "critic.0.weight"));
  EXPECT_TRUE(fs::exists(temp("a") / "progress.csv"));
  EXPECT_TRUE(fs::exists(temp("a") / "config.yaml"));
}

// The envs step on their threads and SAC's critics update side by side:
// neither changes a bit of the weights.
TEST(TrainTest, OneAndTwoThreadsGiveIdenticalWeights) {
  for (const std::string algo : {"ppo", "sac"}) {
    run(algo, temp("one_thread"), 0, false, 1);
    run(algo, temp("two_threads"), 0, false, 2);
    const std::string name = algo == "ppo" ? "actor.2.weight" : "params";
    EXPECT_EQ(weights_of(temp("one_thread"), name), weights_of(temp("two_threads"), name)) << algo;
  }
}

TEST(TrainTest, ResumeEqualsTheUninterruptedRun) {
  for (const std::string algo : {"ppo", "sac"}) {
    const TrainResult whole = run(algo, temp("whole"));
    const TrainResult first = run(algo, temp("parts"), 256);
    EXPECT_TRUE(first.interrupted);
    EXPECT_EQ(first.steps, 256);
    const TrainResult second = run(algo, temp("parts"), 0, true);
    EXPECT_EQ(second.steps, whole.steps);
    const std::string name = algo == "ppo" ? "actor.2.weight" : "params";
    EXPECT_EQ(weights_of(temp("whole"), name), weights_of(temp("parts"), name)) << algo;
  }
}

TEST(TrainTest, ARunFolderIsNotReplacedWithoutOverwrite) {
  run("ppo", temp("keep"));
  TrainOptions opt;
  opt.out_dir = temp("keep");
  const std::string text = tiny_run_yaml("ppo");
  EXPECT_EQ(test::message_of([&] { train(parse_train_config(text, "tiny.yaml"), opt); }),
            temp("keep").string() + ": already exists; choose another --out, pass --overwrite, or --resume it");
  EXPECT_TRUE(fs::exists(temp("keep") / "checkpoint" / "model.safetensors"));
}

TEST(TrainConfigTest, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(test::message_of([] { parse_train_config("name: x\nalgo: dqn\nscenario: a.yaml\n", "run.yaml"); }),
            "run.yaml:2: key 'algo': must be one of ppo, sac, found 'dqn'");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nppo: {epochs: 0}\n", "run.yaml"); }),
            "run.yaml:2: key 'ppo.epochs': must be >= 1");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nppo: {learnig_rate: 1}\n", "run.yaml"); }),
            "run.yaml:2: key 'ppo.learnig_rate': is not a known key");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nenvs: 3\n", "run.yaml"); }),
            "run.yaml:2: key 'envs': must divide ppo.buffer_size (2048)");
  EXPECT_EQ(test::message_of([] { parse_train_config("name: x\n", "run.yaml"); }),
            "run.yaml:1: key 'scenario': give exactly one of 'scenario' and 'curriculum'");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nenv: {reward: win}\n", "run.yaml"); }),
            "run.yaml:2: key 'env.reward': must be one of gor, dpr, mar, pose, found 'win'");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nppo: {clip: 0.3, clip_end: 0.1}\n", "run.yaml"); }),
            "run.yaml:2: key 'ppo.clip_end': needs clip_schedule: linear");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nppo: {action_clip: 0}\n", "run.yaml"); }),
            "run.yaml:2: key 'ppo.action_clip': must be in (0, 10]");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nppo: {init: xavier}\n", "run.yaml"); }),
            "run.yaml:2: key 'ppo.init': must be one of cleanrl, mlagents, found 'xavier'");
  // Every shipped run and hyperparameter file reads.
  for (const auto& f : fs::directory_iterator(test::source_path("scenarios/runs"))) {
    EXPECT_NO_THROW(load_train_config(f.path().string())) << f.path();
  }
}

// The paper's preset computes as ML-Agents does (docs/rarlap/mlagents_fidelity.md).
TEST(TrainConfigTest, TheRarlapPresetIsMlAgentsFaithful) {
  const TrainConfig c = load_train_config(test::source_path("scenarios/runs/rarlap_ppo.yaml"));
  EXPECT_EQ(c.ppo.init, PpoInit::kMlAgents);
  EXPECT_EQ(c.ppo.activation, Activation::kSwish);
  EXPECT_EQ(c.ppo.action_clip, 3.0);
  EXPECT_EQ(c.ppo.advantage_normalization, AdvantageNormalization::kBuffer);
  EXPECT_EQ(c.ppo.entropy_over_actions, EntropyOverActions::kMean);
  EXPECT_EQ(c.ppo.clip.kind, Schedule::Kind::kLinear);
  EXPECT_DOUBLE_EQ(c.ppo.clip.at(0.0), 0.3);
  EXPECT_DOUBLE_EQ(c.ppo.clip.at(1.0), 0.1);
  EXPECT_DOUBLE_EQ(c.ppo.observation_clip, 5.0);
  EXPECT_DOUBLE_EQ(c.ppo.value_coef, 1.0);
}

// A run file's ppo block is read over its hyperparameters file's: a key it
// does not set keeps the file's value, a schedule's end included (a bug
// once reset the clip schedule's end from 0.1 to 0 whenever a ppo block
// was present).
TEST(TrainConfigTest, ARunFilesPpoBlockKeepsTheHyperparameterFilesScheduleEnd) {
  const TrainConfig u = load_train_config(test::source_path("scenarios/runs/rarlap_ppo_unclipped.yaml"));
  EXPECT_FALSE(u.ppo.clip_value);
  EXPECT_EQ(u.ppo.clip.kind, Schedule::Kind::kLinear);
  EXPECT_DOUBLE_EQ(u.ppo.clip.at(1.0), 0.1);
  const TrainConfig k = load_train_config(test::source_path("scenarios/runs/rarlap_ppo_unclipped_clamped.yaml"));
  EXPECT_FALSE(k.ppo.clip_value);
  EXPECT_DOUBLE_EQ(k.ppo.action_clip, 1.0);
  EXPECT_EQ(k.ppo.activation, Activation::kSwish);  // the rest stays ML-Agents'
  EXPECT_DOUBLE_EQ(k.ppo.clip.at(1.0), 0.1);
  const fs::path dir = temp("overlay");
  fs::create_directories(dir);
  std::ofstream(dir / "h.yaml") << "ppo: {clip: 0.3, clip_schedule: linear, clip_end: 0.1}\n";
  auto with = [&](const std::string& block) {
    std::ofstream(dir / "run.yaml") << "scenario: a.yaml\nhyperparameters: h.yaml\nppo: " << block << "\n";
    return load_train_config((dir / "run.yaml").string()).ppo.clip;
  };
  EXPECT_DOUBLE_EQ(with("{clip: 0.2}").at(1.0), 0.1);                     // the start changes, the end stays
  EXPECT_DOUBLE_EQ(with("{clip_end: 0}").at(1.0), 0.0);                   // set explicitly
  EXPECT_DOUBLE_EQ(with("{clip_schedule: constant}").at(1.0), 0.3);       // constant: the start throughout
  std::ofstream(dir / "h.yaml") << "ppo: {clip: 0.3}\n";
  EXPECT_DOUBLE_EQ(with("{clip_schedule: linear}").at(1.0), 0.0);         // newly linear: ML-Agents' end, 0
  fs::remove_all(dir);
}

// Evaluation replays: the same seed gives the same episodes, deterministic
// or sampled; the held-out scenario seeds are distinct.
TEST(EvaluateTest, SameSeedGivesTheSameEpisodesOnHeldOutScenarios) {
  run("ppo", temp("eval"));
  LoadedPolicy policy = load_policy(temp("eval"));
  EXPECT_EQ(policy.config.algo, Algo::kPpo);
  const ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/rarlap.yaml"));
  for (const bool deterministic : {true, false}) {
    EvalOptions opt;
    opt.episodes = 3;
    opt.deterministic = deterministic;
    const std::vector<EvalEpisode> a = evaluate(policy, spec, opt);
    const std::vector<EvalEpisode> b = evaluate(policy, spec, opt);
    ASSERT_EQ(a.size(), 3u);
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].scenario.seed, eval_scenario_seed(opt.seed, static_cast<int>(i)));
      EXPECT_EQ(a[i].steps, b[i].steps);
      EXPECT_EQ(a[i].episode.steps.back().pose.x_m, b[i].episode.steps.back().pose.x_m);
      EXPECT_EQ(a[i].episode.episode_return, b[i].episode.episode_return);
      EXPECT_EQ(a[i].steps + 1, static_cast<int>(a[i].episode.steps.size()));  // steps[0] is the start
    }
  }
  std::set<uint64_t> seeds;
  for (int i = 0; i < 1000; ++i) seeds.insert(eval_scenario_seed(1000, i));
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(eval_scenario_seed(1000, 0), eval_scenario_seed(1001, 0));
}

}  // namespace
}  // namespace parkrl
