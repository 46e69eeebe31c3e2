// Agent: PPO or SAC behind one interface for the training loop, the
// checkpoints and evaluation: one iteration of collecting and learning,
// deterministic actions, and the state as tensors plus JSON.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "trainer/io/progress_log.h"
#include "trainer/io/safetensors.h"
#include "trainer/rl/batch_env.h"
#include "trainer/rl/communicator.h"
#include "trainer/rl/ppo.h"
#include "trainer/rl/sac.h"
#include "trainer/train_config.h"

namespace parkrl {

class Agent {
 public:
  virtual ~Agent() = default;
  // Collects and learns; returns the env steps taken (over all envs).
  virtual int64_t iterate(BatchEnv& env, int64_t steps_done, double progress, EpisodeStats* episodes, LogRow* log) = 0;
  virtual void act_deterministic(const float* raw_obs, int n, float* actions) = 0;
  virtual void act_sampled(const float* raw_obs, int n, Rng& rng, float* actions) = 0;
  virtual TensorMap tensors() = 0;
  virtual std::string state_json() = 0;  // scalars: statistics, RNG, optimiser steps
  // Restores from a checkpoint: an InputError naming `weights_file` for a
  // tensor that does not fit, `state_file` for a missing or mistyped field.
  virtual void restore(const TensorMap& tensors, const std::string& state_json, const std::string& weights_file,
                       const std::string& state_file) = 0;
  // Called after each checkpoint, when the trainer resets the envs.
  virtual void on_env_reset() {}
  // All parameters finite?
  virtual bool finite() = 0;
  // Data parallelism: the ranks to average gradients and statistics over;
  // a rank's own RNG stream (action noise, minibatch order); rank 0's
  // weights on every rank; a checksum of the weights to check agreement.
  virtual void set_communicator(Communicator* comm) = 0;
  virtual void reseed_local(uint64_t seed) = 0;
  virtual void broadcast_weights(Communicator& comm) = 0;
  virtual uint32_t weights_checksum() = 0;
  // The PPO learner inside (imitation warm-starts it), else nullptr.
  virtual Ppo* ppo() { return nullptr; }
};

std::unique_ptr<Agent> make_agent(const TrainConfig& cfg, int observation_size, int action_size);

}  // namespace parkrl
