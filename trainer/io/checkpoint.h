// Checkpoints: RUN/checkpoint/model.safetensors (weights, optimiser moments,
// replay) and RUN/checkpoint/state.json (configuration, normaliser
// statistics, RNG and curriculum state, step, and the CRC-32C and size of
// the weights file). A new checkpoint is written to checkpoint.new/ and
// swapped in by renames, so a crash leaves the last good one. Loading
// refuses a missing, truncated or corrupt checkpoint with an InputError.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "trainer/io/safetensors.h"

namespace parkrl {

// state.json's "format": what save writes and load accepts.
inline constexpr const char* kCheckpointFormat = "parkrl.checkpoint.v1";

struct Checkpoint {
  TensorMap tensors;
  std::string state_json;  // a JSON object
};

// A data-parallel run's other ranks (1, 2, ...): their own weights file
// bytes (safetensors: replay, optimiser state) and state JSON (RNG states),
// kept as rank_<r>.safetensors / rank_<r>.json beside rank 0's files.
struct RankCheckpoint {
  std::string weights_bytes;
  std::string state_json;
};

void save_checkpoint(const std::filesystem::path& run_dir, const TensorMap& tensors, const std::string& state_json,
                     const std::vector<RankCheckpoint>& other_ranks = {});
Checkpoint load_checkpoint(const std::filesystem::path& run_dir);
// Rank r's part (r >= 1) of a data-parallel checkpoint; InputError when the
// checkpoint has no such rank or its files are damaged.
Checkpoint load_rank_checkpoint(const std::filesystem::path& run_dir, int rank);
std::filesystem::path checkpoint_dir(const std::filesystem::path& run_dir);
// The checkpoint's state.json and weights file, for messages.
std::string state_file(const std::filesystem::path& run_dir);
std::string weights_file(const std::filesystem::path& run_dir);

// Runs `read` over fields of a state file: a missing key or a value of the
// wrong type is an InputError naming `state_file`, not an internal error.
void read_state_fields(const std::string& state_file, const std::function<void()>& read);

}  // namespace parkrl
