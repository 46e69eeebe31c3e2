// BatchEnv: what the trainers see of an environment - N copies stepped
// together with auto-reset (the VecEnv contract), actions in [-1, 1]. The
// parking VecEnv and the probe environments implement it; the trainers know
// nothing else of the environment (docs/architecture.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace parkrl {

// How an episode that ended at the last step went.
struct EpisodeEnd {
  double episode_return = 0.0;
  int length = 0;
  bool success = false;
  bool collision = false;  // collision or out of bounds
  std::string level;       // the scenario spec's name (curriculum level)
};

class BatchEnv {
 public:
  virtual ~BatchEnv() = default;
  virtual int num_envs() const = 0;
  virtual int observation_size() const = 0;
  virtual int action_size() const = 0;
  virtual double control_period_s() const { return 0.1; }

  virtual void reset() = 0;
  virtual void step(const float* actions) = 0;  // num_envs x action_size
  virtual const float* observations() const = 0;
  virtual const float* rewards() const = 0;
  virtual const uint8_t* terminated() const = 0;
  virtual const uint8_t* truncated() const = 0;
  virtual const float* final_observation(int i) const = 0;
  virtual EpisodeEnd episode_end(int i) const = 0;  // valid when env i just finished

  // The environments' RNG states, for exact resumption (taken after reset()).
  virtual std::vector<uint64_t> rng_state() const = 0;
  virtual void set_rng_state(const std::vector<uint64_t>& state) = 0;
};

}  // namespace parkrl
