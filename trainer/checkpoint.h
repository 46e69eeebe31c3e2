// Checkpoints: RUN/checkpoint/model.safetensors (weights, optimiser moments,
// replay) and RUN/checkpoint/state.json (configuration, normaliser
// statistics, RNG and curriculum state, step, and the CRC-32C and size of
// the weights file). A new checkpoint is written to checkpoint.new/ and
// swapped in by renames, so a crash leaves the last good one. Loading
// refuses a missing, truncated or corrupt checkpoint with an InputError.
#pragma once

#include <filesystem>
#include <string>

#include "trainer/safetensors.h"

namespace parkrl {

struct Checkpoint {
  TensorMap tensors;
  std::string state_json;  // a JSON object
};

void save_checkpoint(const std::filesystem::path& run_dir, const TensorMap& tensors, const std::string& state_json);
Checkpoint load_checkpoint(const std::filesystem::path& run_dir);
std::filesystem::path checkpoint_dir(const std::filesystem::path& run_dir);

}  // namespace parkrl
