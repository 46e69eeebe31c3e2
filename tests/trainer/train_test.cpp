// The training loop end to end on the paper's scene, tiny: same seed ->
// same weights; resume == uninterrupted; configuration errors.
#include "trainer/trainer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "test_paths.h"
#include "scenario/spec_yaml.h"
#include "trainer/curriculum.h"
#include "env/held_out_seeds.h"
#include "trainer/evaluate.h"
#include "trainer/io/checkpoint.h"
#include "trainer/agent.h"
#include "trainer/widen_inputs.h"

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

// A tiny PPO run on bay_easy in full control, with `env_keys` (", key: value"
// pairs) in its env mapping; `tail` ends the file (init_from and the like).
std::string tiny_bay_run_yaml(const std::string& env_keys, int total_steps, const std::string& tail) {
  return "name: tiny\nalgo: ppo\nscenario: " + test::source_path("scenarios/bay_easy.yaml") +
         "\nenv: {control: full, max_steps: 50" + env_keys + "}" +
         "\nppo: {buffer_size: 64, minibatch_size: 32, epochs: 1, hidden_units: 16}" +
         "\nenvs: 2\nthreads: 1\ntotal_steps: " + std::to_string(total_steps) + "\n" + tail;
}

// Trains the run file `text` (read as if it were scenarios/runs/tiny.yaml) into `out`, replacing it.
TrainResult train_text(const std::string& text, const fs::path& out) {
  TrainOptions opt;
  opt.out_dir = out;
  opt.overwrite = true;
  opt.config_text = text;
  return train(parse_train_config(text, test::source_path("scenarios/runs/tiny.yaml")), opt);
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
  // The run file is named relative to the run folder (the same bytes
  // wherever the repository is cloned), and found from there again.
  const fs::path run_file = fs::absolute(test::source_path("scenarios/runs/tiny.yaml"));
  const std::string named = nlohmann::json::parse(load_checkpoint(temp("a")).state_json).at("config_file");
  EXPECT_FALSE(fs::path(named).is_absolute()) << named;
  EXPECT_EQ((fs::absolute(temp("a")) / named).lexically_normal(), run_file.lexically_normal());
  EXPECT_EQ(checkpoint_config(temp("a")).file, run_file.lexically_normal().string());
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

// Bad input that shows only when the first scenarios are drawn (no attempt
// places the start on the lane) leaves no run folder behind, and the one
// --overwrite would have replaced keeps its files.
TEST(TrainTest, BadInputFoundLateLeavesNoFolderAndLosesNone) {
  const fs::path spec = temp("far_spec.yaml");
  std::ofstream(spec) << "name: far\nlot: {dir: " << test::source_path("sumo_net/bay")
                      << "}\ntarget: {choose: any_free}\nstart: {mode: lane, distance_m: [400, 500]}\nmax_attempts: 5\n";
  const std::string text = "name: far\nalgo: ppo\nscenario: " + spec.string() +
                           "\nenv: {control: full, observation: ego, max_steps: 50}"
                           "\nppo: {buffer_size: 64, minibatch_size: 32, epochs: 1, hidden_units: 16}"
                           "\nenvs: 4\nthreads: 1\ntotal_steps: 128\n";
  auto far_run = [&](const fs::path& out) { train_text(text, out); };
  const fs::path fresh = temp("late_fresh");
  fs::remove_all(fresh);
  const std::string why = test::message_of([&] { far_run(fresh); });
  EXPECT_NE(why.find("no feasible scenario in 5 attempts"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(fresh));

  const fs::path kept = temp("late_kept");
  run("ppo", kept);
  const std::vector<uint8_t> before = weights_of(kept, "actor.2.weight");
  EXPECT_NE(test::message_of([&] { far_run(kept); }).find("no feasible scenario in 5 attempts"), std::string::npos);
  EXPECT_EQ(weights_of(kept, "actor.2.weight"), before);
  for (const auto& entry : fs::directory_iterator(kept.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".replaced-"), std::string::npos) << entry.path();
  }
}

// A replacing run killed outright (SIGKILL) before its first checkpoint
// leaves the old run set aside as .NAME.replaced-PID: the next train on the
// folder puts it back, whole, and resumes it.
TEST(TrainTest, ARunSetAsideByAKilledReplacementComesBack) {
  const fs::path out = temp("set_aside"), whole = temp("set_aside_whole");
  run("ppo", whole);
  run("ppo", out, 256);
  pid_t dead = 999999;
  while (::kill(dead, 0) == 0 || errno != ESRCH) ++dead;
  const fs::path aside = out.parent_path() / ("." + out.filename().string() + ".replaced-" + std::to_string(dead));
  fs::remove_all(aside);
  fs::rename(out, aside);
  fs::create_directories(out);
  std::ofstream(out / "config.yaml") << "the killed run's\n";
  run("ppo", out, 0, /*resume=*/true);  // the checkpoint at step 256 is back: the resumed run ends as the whole one
  EXPECT_FALSE(fs::exists(aside));
  EXPECT_EQ(weights_of(out, "actor.2.weight"), weights_of(whole, "actor.2.weight"));
}

// A diverging run (a learning rate far beyond what a run file may give, set
// here on the parsed configuration) stops before anything non-finite is
// saved, says so, and keeps its last good checkpoint, which loads.
TEST(TrainTest, ADivergingRunStopsAndKeepsItsLastGoodCheckpoint) {
  const std::string text = tiny_run_yaml("ppo");
  TrainConfig cfg = parse_train_config(text, test::source_path("scenarios/runs/tiny.yaml"));
  cfg.ppo.learning_rate = Schedule{Schedule::Kind::kConstant, 1e30, 1e30};
  cfg.total_steps = 20000;
  TrainOptions opt;
  opt.out_dir = temp("diverging");
  opt.overwrite = true;
  opt.config_text = text;
  std::string message;
  try {
    train(cfg, opt);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  const std::string tail = "is not finite; training stopped, the last good checkpoint is kept in " +
                           (temp("diverging") / "checkpoint").string();
  ASSERT_GE(message.size(), tail.size()) << message;
  EXPECT_EQ(message.substr(message.size() - tail.size()), tail);
  const LoadedPolicy policy = load_policy(temp("diverging"));
  EXPECT_TRUE(policy.agent->finite());
}

// What a checkpoint holds is checked when it is loaded, not only its bytes:
// weights that are not numbers (under a valid CRC), a format of another
// version, an algorithm that is not its configuration's, and a broken
// configuration inside state.json, which is named as state.json's.
TEST(TrainTest, ACheckpointsContentIsCheckedWhenLoaded) {
  const fs::path dir = temp("content");
  run("ppo", dir);
  const Checkpoint good = load_checkpoint(dir);
  const std::string state_file_name = (dir / "checkpoint" / "state.json").string();
  auto with_state = [&](const std::string& key, const std::function<std::string(std::string)>& change) {
    nlohmann::json state = nlohmann::json::parse(good.state_json);
    state[key] = change(state.at(key).get<std::string>());
    save_checkpoint(dir, good.tensors, state.dump(1));
    return test::message_of([&] { load_policy(dir); });
  };
  EXPECT_EQ(with_state("format", [](std::string) { return "parkrl.checkpoint.v9"; }),
            state_file_name + ": format 'parkrl.checkpoint.v9' is not parkrl.checkpoint.v1, the one this parkrl reads");
  EXPECT_EQ(with_state("algo", [](std::string) { return "sac"; }),
            state_file_name + ": algo 'sac' differs from its config_yaml's 'ppo'");
  EXPECT_EQ(with_state("config_yaml", [](std::string yaml) { return yaml.replace(yaml.find("name:"), 5, "nmae:"); }),
            state_file_name + ": config_yaml: key 'nmae': is not a known key");
  TensorMap poisoned = good.tensors;
  Tensor& first = poisoned.begin()->second;
  std::vector<float> values = first.as_f32();
  values[0] = std::numeric_limits<float>::quiet_NaN();
  first = Tensor::f32(first.shape, values.data());
  save_checkpoint(dir, poisoned, good.state_json);
  EXPECT_EQ(test::message_of([&] { load_policy(dir); }),
            (dir / "checkpoint" / "model.safetensors").string() + ": holds weights that are not finite (NaN or inf)");
  save_checkpoint(dir, good.tensors, good.state_json);
  EXPECT_NO_THROW(load_policy(dir));
}

// init_from starts a new run from another run's checkpoint: with the actor
// frozen for the whole run (the critic warm-up) the actor ends as the
// checkpoint's, not as a fresh initialisation; a checkpoint of another
// algorithm is refused before the run folder is made.
TEST(TrainTest, AWarmStartBeginsFromTheCheckpointsWeights) {
  const fs::path from = temp("warm_from");
  run("ppo", from);
  auto warm_run = [&](const std::string& init_dir, const fs::path& out) {
    std::string text = tiny_run_yaml("ppo") + "init_from: " + init_dir + "\nimitation: {critic_warmup_steps: 100000}\n";
    text.replace(text.find("seed: 3"), 7, "seed: 4");
    return train_text(text, out);
  };
  const fs::path warm = temp("warm");
  EXPECT_EQ(warm_run(from.string(), warm).steps, 512);
  EXPECT_EQ(weights_of(warm, "actor.2.weight"), weights_of(from, "actor.2.weight"));
  EXPECT_NE(weights_of(warm, "critic.0.weight"), weights_of(from, "critic.0.weight"));
  // init_from_log_std replaces the checkpoint's exploration (the actor frozen, it stays).
  const fs::path wider = temp("warm_wider");
  EXPECT_EQ(warm_run(from.string() + "\ninit_from_log_std: -1.25", wider).steps, 512);
  const std::vector<uint8_t> log_std = weights_of(wider, "log_std");
  ASSERT_GE(log_std.size(), sizeof(float));
  float first = 0.0f;
  std::memcpy(&first, log_std.data(), sizeof(float));
  EXPECT_FLOAT_EQ(first, -1.25f);
  EXPECT_NE(log_std, weights_of(from, "log_std"));
  EXPECT_EQ(weights_of(wider, "actor.2.weight"), weights_of(from, "actor.2.weight"));

  const fs::path sac = temp("warm_sac");
  run("sac", sac);
  const fs::path refused = temp("warm_refused");
  fs::remove_all(refused);
  EXPECT_EQ(test::message_of([&] { warm_run(sac.string(), refused); }),
            (sac / "checkpoint" / "state.json").string() + ": init_from's algo 'sac' differs from this run's 'ppo'");
  EXPECT_FALSE(fs::exists(refused));
}

// A warm start may change the sensor's mount height (the network's inputs
// stay the same rays and range), not its rays.
TEST(TrainTest, WarmStartKeepsTheRaysNotTheMountHeight) {
  auto sensor_run = [](const std::string& sensor, const std::string& init_dir, const fs::path& out) {
    return train_text(tiny_bay_run_yaml(", observation: ego, sensor: " + sensor, 64,
                                        init_dir.empty() ? "" : "init_from: " + init_dir + "\n"),
                      out);
  };
  const fs::path from = temp("sensor_from");
  sensor_run("lidar120", "", from);
  const fs::path low = temp("sensor_low");
  EXPECT_EQ(sensor_run("lidar120_low", from.string(), low).steps, 64);
  const fs::path other = temp("sensor_other");
  fs::remove_all(other);
  EXPECT_EQ(test::message_of([&] { sensor_run("lidar64", from.string(), other); }),
            (from / "checkpoint" / "state.json").string() +
                ": init_from's env.sensor 'lidar120' differs from this run's 'lidar64'");
  EXPECT_FALSE(fs::exists(other));
}

// A warm start onto more inputs (the ray velocities and the pose history)
// widens the checkpoint: the widened network decides as the checkpoint
// did, whatever the new inputs read, and with the actor frozen the run
// keeps the old inputs' weights and zero for the new ones.
TEST(TrainTest, AWarmStartOntoMoreInputsDecidesAsTheCheckpointDid) {
  auto bay_run = [](const std::string& extra_env, const std::string& init_dir, const fs::path& out) {
    return train_text(tiny_bay_run_yaml(", observation: slot" + extra_env, 128,
                                        init_dir.empty() ? "" : "init_from: " + init_dir +
                                                                    "\nimitation: {critic_warmup_steps: 100000}\n"),
                      out);
  };
  const fs::path from = temp("inputs_from");
  bay_run("", "", from);
  const std::string wider_env = ", ray_velocities: true, pose_history_steps: [10, 40]";
  const fs::path wide = temp("inputs_wide");
  EXPECT_EQ(bay_run(wider_env, from.string(), wide).steps, 128);

  // The checkpoint widened as the warm start widens it, against itself.
  const LoadedPolicy before = load_policy(from), after = load_policy(wide);
  const int n = before.observation_size, wide_n = after.observation_size;
  ASSERT_GT(wide_n, n);
  Checkpoint ckpt = load_checkpoint(from);
  std::string agent_state = nlohmann::json::parse(ckpt.state_json).at("agent").dump();
  widen_ppo_inputs(widened_input_columns(before.config.env, n, after.config.env, wide_n, "x"), &ckpt.tensors,
                   &agent_state, "x");
  std::unique_ptr<Agent> widened = make_agent(before.config, wide_n, 2);
  widened->restore(ckpt.tensors, agent_state, "x", "x");
  Rng rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<float> obs(static_cast<size_t>(wide_n));
    for (float& x : obs) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    std::vector<float> a(2), b(2);
    before.agent->act_deterministic(obs.data(), 1, a.data());  // its first n inputs
    widened->act_deterministic(obs.data(), 1, b.data());
    EXPECT_NEAR(a[0], b[0], 1e-6);
    EXPECT_NEAR(a[1], b[1], 1e-6);
  }
  // The run: the frozen actor's first layer is the checkpoint's, then zeros.
  const std::vector<float> w0 = load_checkpoint(from).tensors.at("actor.0.weight").as_f32();
  const std::vector<float> w1 = load_checkpoint(wide).tensors.at("actor.0.weight").as_f32();
  ASSERT_EQ(w1.size() * static_cast<size_t>(n), w0.size() * static_cast<size_t>(wide_n));
  for (size_t r = 0; r < w0.size() / static_cast<size_t>(n); ++r) {
    for (int c = 0; c < wide_n; ++c) {
      const float want = c < n ? w0[r * static_cast<size_t>(n) + static_cast<size_t>(c)] : 0.0f;
      ASSERT_EQ(w1[r * static_cast<size_t>(wide_n) + static_cast<size_t>(c)], want) << "row " << r << " input " << c;
    }
  }
  // Back to fewer inputs is refused, before the run folder is made.
  const fs::path narrow = temp("inputs_narrow");
  fs::remove_all(narrow);
  EXPECT_EQ(test::message_of([&] { bay_run(", pose_history_steps: [10]", wide.string(), narrow); }),
            (wide / "checkpoint" / "state.json").string() +
                ": init_from observes env.ray_velocities, which this run's env drops");
  EXPECT_FALSE(fs::exists(narrow));
}

TEST(TrainConfigTest, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(test::message_of([] { parse_train_config("name: x\nalgo: dqn\nscenario: a.yaml\n", "run.yaml"); }),
            "run.yaml:2: key 'algo': must be one of ppo, sac, found 'dqn'");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nppo: {epochs: 0}\n", "run.yaml"); }),
            "run.yaml:2: key 'ppo.epochs': must be in [1, 1000] (docs/input_limits.md), found 0");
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
  // Env keys that only the env's construction checked before, located here.
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nenv:\n  sensor: sonar\n", "run.yaml"); }),
            "run.yaml:3: key 'env.sensor': unknown preset 'sonar' (known: rarlap, lidar64, lidar120, lidar120_low)");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nenv: {vehicle: truck}\n", "run.yaml"); }),
            "run.yaml:2: key 'env.vehicle': unknown preset 'truck' (known: rarlap, passenger)");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\nenv: {control_period_s: 0.105}\n", "run.yaml"); }),
            "run.yaml:2: key 'env.control_period_s': must be a whole multiple of sim.step_s (0.02), found 0.105");
  EXPECT_EQ(test::message_of([] {
              parse_train_config("scenario: a.yaml\nimitation: {demo_episodes: 10}\ninit_from: run\n", "run.yaml");
            }),
            "run.yaml:3: key 'init_from': starts from a trained checkpoint: it excludes imitation "
            "(imitation.demo_episodes)");
  EXPECT_EQ(test::message_of([] { parse_train_config("scenario: a.yaml\ninit_from_log_std: -1\n", "run.yaml"); }),
            "run.yaml:2: key 'init_from_log_std': needs init_from and algo: ppo");
  // Every count bounds its work, and values that mean nothing are refused
  // before any work (docs/input_limits.md, "Run files").
  const std::pair<std::string, std::string> bounds[] = {
      {"log_every_steps: 0", "run.yaml:2: key 'log_every_steps': must be in [1, 1000000000000] (docs/input_limits.md), found 0"},
      {"seed: -1", "run.yaml:2: key 'seed': must be in [0, 9007199254740992] (docs/input_limits.md), found -1"},
      {"seed: 1.5", "run.yaml:2: key 'seed': must be a whole number, found 1.5"},
      {"seed: 1e30", "run.yaml:2: key 'seed': must be in [0, 9007199254740992] (docs/input_limits.md), found 1e+30"},
      {"stats_window_episodes: 0", "run.yaml:2: key 'stats_window_episodes': must be in [1, 100000] (docs/input_limits.md), found 0"},
      {"ppo: {hidden_units: 1000000}", "run.yaml:2: key 'ppo.hidden_units': must be in [1, 4096] (docs/input_limits.md), found 1000000"},
      {"ppo: {buffer_size: 2000000000}", "run.yaml:2: key 'ppo.buffer_size': must be in [1, 1000000] (docs/input_limits.md), found 2000000000"},
      {"ppo: {learning_rate: 1e300}", "run.yaml:2: key 'ppo.learning_rate': must be in [0, 1] (docs/input_limits.md), found 1e+300"},
      {"ppo: {adam_eps: 0}", "run.yaml:2: key 'ppo.adam_eps': must be above 0 (docs/input_limits.md), found 0"},
      {"ppo: {clip: -0.2}", "run.yaml:2: key 'ppo.clip': must be in [0, 10] (docs/input_limits.md), found -0.2"},
      {"ppo: {max_grad_norm: -1}", "run.yaml:2: key 'ppo.max_grad_norm': must be in [0, 1000000] (docs/input_limits.md), found -1"},
      {"sac: {learning_starts: -5}", "run.yaml:2: key 'sac.learning_starts': must be in [0, 10000000] (docs/input_limits.md), found -5"},
      {"env: {max_steps: 100000000}", "run.yaml:2: key 'env.max_steps': must be in [1, 100000] (docs/input_limits.md), found 100000000"},
      {"env: {sim: {substeps: 100000}}", "run.yaml:2: key 'env.sim.substeps': must be in [1, 1000] (docs/input_limits.md), found 100000"},
      {"env: {control_period_s: 0}", "run.yaml:2: key 'env.control_period_s': must be above 0 (docs/input_limits.md), found 0"},
      {"env: {pose_history_steps: [10, 0]}", "run.yaml:2: key 'env.pose_history_steps': must be in [1, 10000] (docs/input_limits.md), found 0"},
      {"env: {pose_history_steps: [10, 2.5]}", "run.yaml:2: key 'env.pose_history_steps': must be a whole number, found 2.5"},
      {"env: {pose_history_steps: [20, 10]}", "run.yaml:2: key 'env.pose_history_steps': must increase (decisions back, each once), found 10 after 20"},
      {"env: {pose_history_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}", "run.yaml:2: key 'env.pose_history_steps': must have at most 16 entries (docs/input_limits.md), found 17"},
      {"env: {parking: {min_inside_fraction: -0.5}}", "run.yaml:2: key 'env.parking.min_inside_fraction': must be in [0, 1] (docs/input_limits.md), found -0.5"},
      {"imitation: {dagger_rounds: 1000000}", "run.yaml:2: key 'imitation.dagger_rounds': must be in [0, 100] (docs/input_limits.md), found 1000000"},
      {"envs: 100000", "run.yaml:2: key 'envs': must be in [1, 4096] (docs/input_limits.md), found 100000"},
  };
  for (const auto& [line, want] : bounds) {
    EXPECT_EQ(test::message_of([&] { parse_train_config("scenario: a.yaml\n" + line + "\n", "run.yaml"); }), want) << line;
  }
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

// A checkpoint knows the vehicle it drove: another one in the scenario is
// refused, at the scenario's vehicle key.
TEST(EvaluateTest, AnotherVehicleThanTheCheckpointsIsRefused) {
  run("ppo", temp("eval_vehicle"));
  LoadedPolicy policy = load_policy(temp("eval_vehicle"));
  EXPECT_EQ(policy.vehicle, "rarlap");
  ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/rarlap.yaml"));
  spec.vehicle = "passenger";
  EvalOptions opt;
  opt.episodes = 1;
  EXPECT_EQ(test::message_of([&] { evaluate(policy, spec, opt); }),
            spec.file + ":" + std::to_string(spec.line_of("vehicle")) + ": key 'vehicle': 'passenger' is not the vehicle " +
                "the checkpoint in " + temp("eval_vehicle").string() + " was trained with ('rarlap')");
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
