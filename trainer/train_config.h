// TrainConfig: one training run - algorithm and hyperparameters, the
// environment, the scenario spec or curriculum, parallelism, budget and
// checkpoints. Read from a run YAML (scenarios/runs/*.yaml) that may name a
// hyperparameter file (trainer/configs/*.yaml); unknown keys and wrong types
// are errors "file:line: key 'a.b': what".
#pragma once

#include <cstdint>
#include <string>

#include "env/env_config.h"
#include "trainer/ppo.h"
#include "trainer/sac.h"

namespace parkrl {

enum class Algo { kPpo, kSac };
const char* to_string(Algo a);

struct TrainConfig {
  std::string name = "run";
  std::string file;             // where it was read from
  Algo algo = Algo::kPpo;
  PpoConfig ppo;
  int ppo_buffer_size = 2048;   // steps per PPO update over all envs (rollout = buffer / envs)
  SacConfig sac;
  EnvConfig env;
  std::string scenario_file;    // a ScenarioSpec YAML (absolute or relative to the working folder)
  std::string curriculum_file;  // or a curriculum YAML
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
// Reads `ppo:` and `sac:` mappings (a hyperparameter file) into `cfg`.
void read_hyperparameters(const std::string& yaml_text, const std::string& file, TrainConfig* cfg);

}  // namespace parkrl
