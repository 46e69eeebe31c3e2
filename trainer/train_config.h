// TrainConfig: one training run - algorithm and hyperparameters, the
// environment, the scenario spec or curriculum, parallelism, budget and
// checkpoints. Read from a run YAML (scenarios/runs/*.yaml) that may name a
// hyperparameter file (trainer/configs/*.yaml); unknown keys and wrong types
// are errors "file:line: key 'a.b': what".
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "env/env_config.h"
#include "trainer/rl/ppo.h"
#include "trainer/rl/sac.h"

namespace parkrl {

enum class Algo { kPpo, kSac };
const char* to_string(Algo a);

// Who labels the imitation data. kAuto: the env's route guide for the
// `guided` observation, else the planner driver (one plan per episode);
// kReplan: a fresh plan from every labelled state (env/replan_teacher.h), so
// that labels are a function of the state, for learners that see no route;
// kStandstill: a fresh plan whenever the car stands, followed while it moves
// (labels a function of the state and the last stop, which `slot` shows).
enum class ImitationTeacher { kAuto, kReplan, kStandstill };
const char* to_string(ImitationTeacher t);

// The most envs imitation's episodes may be split over.
constexpr int kMaxImitationLanes = 64;
// Bounds that the run file and `parkrl bench`'s flags share (docs/input_limits.md).
constexpr int kMaxEnvs = 4096;
constexpr int kMaxThreads = 256;
constexpr int kMaxDemoEpisodes = 100000;
constexpr int kMaxImitationEpochs = 1000;
constexpr int kMaxDaggerRounds = 100;
constexpr int kMaxDaggerEpisodes = 100000;
constexpr int kMaxEpisodeSteps = 100000;  // env.max_steps, drive --max-steps
// env.pose_history_steps: the ring holds one pose per decision back.
constexpr size_t kMaxPoseHistoryEntries = 16;
constexpr int kMaxPoseHistoryDecisions = 10000;
constexpr int64_t kMaxSeed = int64_t{1} << 53;  // exact in a double (YAML numbers are read as doubles)
constexpr int64_t kMaxTotalSteps = 1'000'000'000'000;

// Imitation of the planner before reinforcement learning (trainer/imitation.h):
// behaviour cloning on the expert's demonstrations, then DAgger rounds. PPO only.
struct ImitationConfig {
  ImitationTeacher teacher = ImitationTeacher::kAuto;
  int replan_every = 1;         // kReplan: decisions between fresh plans (labels), in [1, kMaxReplanEvery] (env/replan_teacher.h)
  // Episodes are split over this many envs of their own that collect on the
  // run's threads; the data is joined in lane order, so a seed gives the same
  // bytes for any thread count (and 1 lane the single-env stream of before).
  int lanes = 1;                // in [1, kMaxImitationLanes]
  int demo_episodes = 0;        // expert episodes to clone; 0: no imitation
  int epochs = 30;              // over the demonstrations
  int dagger_rounds = 0;
  int dagger_episodes = 100;    // learner-driven episodes per round, every state labelled
  int dagger_epochs = 10;       // over all the data after each round
  double first_round_beta = 0.5;  // round 1: the share of decisions the expert takes
  double learning_rate = 1e-3;
  // PPO's exploration noise after imitation (log std per action): the
  // cloned policy is precise, the initial std of 0.6 would undo it.
  double log_std_after = -2.0;
  // PPO's first env steps after imitation train the critic only (the actor
  // frozen), so that its advantages are estimates before the policy moves.
  // An experiment: the shipped recipe does not use it (docs/learned_parker.md).
  int critic_warmup_steps = 0;
  bool enabled() const { return demo_episodes > 0; }
};

struct TrainConfig {
  std::string name = "run";
  std::string file;             // where it was read from
  Algo algo = Algo::kPpo;
  PpoConfig ppo;
  int ppo_buffer_size = 2048;   // steps per PPO update over all envs (rollout = buffer / envs)
  SacConfig sac;
  ImitationConfig imitation;
  EnvConfig env;
  std::string scenario_file;    // a ScenarioSpec YAML (absolute or relative to the working folder)
  std::string curriculum_file;  // or a curriculum YAML
  // A run folder whose checkpoint the new run starts from (fine-tuning on
  // other scenarios): its weights, normaliser statistics and optimiser
  // moments; the step counter, schedules and curriculum start afresh. Its
  // env must observe and act as this run's does. Empty: fresh weights.
  std::string init_from;
  // PPO's policy log std after the warm start (more exploration for the new
  // scenarios or dynamics); NaN: the checkpoint's.
  double init_from_log_std = std::numeric_limits<double>::quiet_NaN();
  int envs = 16;
  int threads = 2;
  uint64_t seed = 1;
  int64_t total_steps = 1000000;
  int64_t checkpoint_every_steps = 200000;
  int64_t log_every_steps = 20000;
  int stats_window_episodes = 100;  // the console's and log's success rate window
};

// Paths inside are resolved against the file's folder.
TrainConfig parse_train_config(const std::string& yaml_text, const std::string& file);
TrainConfig load_train_config(const std::string& path);
// Reads a mapping of a run file's `env:` keys (YAML or JSON text) onto
// `env`, with the run file's checks: the Python module's env overrides.
void read_env_config(const std::string& yaml_text, const std::string& file, EnvConfig* env);
// Reads `ppo:` and `sac:` mappings (a hyperparameter file) into `cfg`.
void read_hyperparameters(const std::string& yaml_text, const std::string& file, TrainConfig* cfg);

}  // namespace parkrl
