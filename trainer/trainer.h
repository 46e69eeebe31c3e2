// The training loop: builds the environments and the agent from a
// TrainConfig, then iterates - collect and learn, feed the curriculum, log
// (console, CSV, TensorBoard), checkpoint - until the step budget is spent
// or a stop is requested. Resumes exactly from the last checkpoint: at every
// checkpoint the environments are reset, in the interrupted run and in the
// uninterrupted one alike.
#pragma once

#include <atomic>
#include <filesystem>
#include <ostream>
#include <string>

#include "trainer/rl/communicator.h"
#include "trainer/train_config.h"

namespace parkrl {

struct TrainOptions {
  std::filesystem::path out_dir;
  bool resume = false;
  bool overwrite = false;
  int64_t total_steps_override = 0;      // > 0: replaces the config's budget
  int64_t stop_after_steps = 0;          // > 0: stop (with a checkpoint) once this many steps are done
  const std::atomic<bool>* stop = nullptr;  // set by SIGINT: checkpoint and return
  std::ostream* console = nullptr;
  std::string config_text;  // the run YAML, kept in the run folder and checkpoints
  // Data-parallel training over the ranks of an MPI job (not owned; null:
  // one process). Every rank runs `envs` environments of its own; steps count
  // over all ranks; rank 0 writes the logs and checkpoints.
  Communicator* comm = nullptr;
};

struct TrainResult {
  int64_t steps = 0;
  double wall_s = 0.0;
  double steps_per_s = 0.0;
  double success_rate = 0.0;    // over the last stats_window_episodes episodes
  double collision_rate = 0.0;
  double return_mean = 0.0;
  int64_t episodes = 0;
  std::string lesson;
  bool interrupted = false;
};

TrainResult train(TrainConfig config, const TrainOptions& options);

// A run's configuration as its checkpoint saved it (for --resume and eval).
TrainConfig checkpoint_config(const std::filesystem::path& run_dir, std::string* config_text = nullptr);
// The same from a checkpoint already loaded (its state.json text).
TrainConfig checkpoint_config(const std::string& state_json, const std::filesystem::path& run_dir,
                              std::string* config_text = nullptr);

}  // namespace parkrl
