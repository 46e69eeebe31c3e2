// The run folder and the training state a checkpoint holds: preparing the
// folder (new, replaced or resumed), restoring a rank from its checkpoint,
// and saving every rank's state as one checkpoint (rank 0 writes it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "trainer/agent.h"
#include "trainer/curriculum.h"
#include "trainer/io/checkpoint.h"
#include "trainer/parking_batch_env.h"
#include "trainer/rl/communicator.h"
#include "trainer/trainer.h"

namespace parkrl {

// What a rank resumes from: its weights and its state.json (rank r > 0:
// rank 0's state with the rank's own agent and env RNG fields).
struct ResumePoint {
  Checkpoint checkpoint;
  std::string state_json;
};

// A new run's folder until its first checkpoint: destroyed before keep(),
// it removes the folder and puts back the one --overwrite set aside, so
// that bad input found late (a scenario that no attempt generates) leaves
// no folder behind and loses none. keep() removes the folder set aside.
class NewRunFolder {
 public:
  NewRunFolder() = default;
  NewRunFolder(const NewRunFolder&) = delete;
  NewRunFolder& operator=(const NewRunFolder&) = delete;
  ~NewRunFolder();
  void start(std::filesystem::path run, std::filesystem::path set_aside);
  void keep();

 private:
  std::filesystem::path run_, set_aside_;
  bool pending_ = false;
};

// Rank 0 creates, replaces or checks the run folder (--resume needs the
// rank count it was written with); an InputError there is every rank's
// error. On resume every rank returns what it restores from; a new run's
// folder is `fresh`'s until kept.
ResumePoint prepare_run_folder(const std::filesystem::path& run, const TrainOptions& options, Communicator& comm,
                               NewRunFolder* fresh);

struct RunCounters {
  int64_t steps = 0;     // env steps over all ranks
  int64_t episodes = 0;  // finished episodes over all ranks
};

// Puts the agent, the environments' RNGs and the curriculum back where the
// checkpoint left them; a missing or mistyped field is an InputError naming
// state.json.
RunCounters restore_run(const ResumePoint& from, const std::filesystem::path& run, int envs, Agent& agent,
                        ParkingBatchEnv& env, Curriculum& curriculum);

// A new run's warm start (TrainConfig::init_from): the checkpoint, refused
// as bad input, before the run folder is made, when its algorithm, control,
// observation, sensor or action inputs differ from this run's (the same
// sizes could mean other things). Every rank loads the same file.
Checkpoint load_warm_start(const TrainConfig& config);
// The agent takes the checkpoint's weights, statistics and optimiser state;
// an InputError when the checkpoint drove another vehicle than `vehicle`.
// When this run's `env` observes more (observation_size inputs), the
// checkpoint is widened to them first (widen_inputs.h).
void apply_warm_start(const Checkpoint& from, const std::filesystem::path& init_dir, const std::string& vehicle,
                      const EnvConfig& env, int observation_size, Agent& agent);

// Every rank's part goes to rank 0, which writes the checkpoint
// (io/checkpoint.h). Collective: every rank calls it.
void save_run_checkpoint(const std::filesystem::path& run, const TrainConfig& config, const std::string& config_text,
                         const RunCounters& counters, Agent& agent, ParkingBatchEnv& env, Curriculum& curriculum,
                         Communicator& comm);

}  // namespace parkrl
