// A warm start (TrainConfig::init_from) onto an observation with more
// inputs: the ray velocities (EnvConfig::ray_velocities) or poses of the
// car's own history (EnvConfig::pose_history_steps) that the checkpoint's
// run did not have. The new inputs' first-layer weights start at zero, so
// the widened network acts and values exactly as the checkpoint did until
// training gives them weight (docs/planner_free_parker.md, "A memory of
// its own poses"). PPO only: SAC's replay buffer holds old-sized rows.
#pragma once

#include <string>
#include <vector>

#include "env/env_config.h"
#include "trainer/io/safetensors.h"

namespace parkrl {

// For each input of the observation `now` (now_size values), the index of
// the same input in the checkpoint's `was` (was_size values), or -1 for an
// input that `was` lacked. Both layouts end [ray velocities][pose history]
// after a common part. An InputError naming `where` when `now` drops an
// input of `was`, or when the sizes do not add up.
std::vector<int> widened_input_columns(const EnvConfig& was, int was_size, const EnvConfig& now, int now_size,
                                       const std::string& where);

// True when `now` has every extra input of `was` and at least one more
// (checked before the sizes are known; widened_input_columns maps them).
bool widens_inputs(const EnvConfig& was, const EnvConfig& now, const std::string& where);

// The PPO checkpoint's tensors and agent state for the wider observation:
// the actor's and the critic's first-layer weight columns per `columns`
// (0 for a new input), the observation statistics (mean 0 and variance 1
// for a new input: they keep the checkpoint's count, so a new input goes in
// nearly as the env writes it, within [-1, 1]; a count cut so that the
// first rollouts measure it re-measures the old inputs as well, which broke
// the shipped parker, docs/planner_free_parker.md), and Adam started
// afresh (its moments are per parameter, and the parameters moved).
void widen_ppo_inputs(const std::vector<int>& columns, TensorMap* tensors, std::string* agent_state_json,
                      const std::string& where);

}  // namespace parkrl
