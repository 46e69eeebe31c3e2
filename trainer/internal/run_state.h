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

// Rank 0 creates, replaces or checks the run folder (--resume needs the
// rank count it was written with); an InputError there is every rank's
// error. On resume every rank returns what it restores from.
ResumePoint prepare_run_folder(const std::filesystem::path& run, const TrainOptions& options, Communicator& comm);

struct RunCounters {
  int64_t steps = 0;     // env steps over all ranks
  int64_t episodes = 0;  // finished episodes over all ranks
};

// Puts the agent, the environments' RNGs and the curriculum back where the
// checkpoint left them; a missing or mistyped field is an InputError naming
// state.json.
RunCounters restore_run(const ResumePoint& from, const std::filesystem::path& run, int envs, Agent& agent,
                        ParkingBatchEnv& env, Curriculum& curriculum);

// Every rank's part goes to rank 0, which writes the checkpoint
// (io/checkpoint.h). Collective: every rank calls it.
void save_run_checkpoint(const std::filesystem::path& run, const TrainConfig& config, const std::string& config_text,
                         const RunCounters& counters, Agent& agent, ParkingBatchEnv& env, Curriculum& curriculum,
                         Communicator& comm);

}  // namespace parkrl
