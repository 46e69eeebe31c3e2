// Probe environments (docs/peers.md): tiny BatchEnvs whose right answers are
// known, so a trainer bug shows up in seconds. Observation and action are
// one value each.
#pragma once

#include <vector>

#include "core/rng.h"
#include "trainer/rl/batch_env.h"

namespace parkrl {

enum class Probe {
  kConstant,        // reward 1, one step: V = 1
  kObsReward,       // obs +-1, reward = obs, one step: V(obs) = obs
  kTwoStep,         // obs 0 then obs 1, reward 1 at the end: V(0) = gamma, V(1) = 1
  kActionReward,    // reward +1 if a > 0 else -1, one step: the policy picks a > 0
  kObsActionReward, // obs +-1, reward +1 if a has the sign of obs: the policy follows obs
  kIdentity,        // obs x in [-1, 1], reward -(a - x)^2, one step: optimum 0
  kTimeout,         // reward 1 forever, truncated after `horizon` steps: V = 1 / (1 - gamma)
};

class ProbeEnv : public BatchEnv {
 public:
  ProbeEnv(Probe probe, int num_envs, uint64_t seed, int horizon = 10);

  int num_envs() const override { return n_; }
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  void reset() override;
  void step(const float* actions) override;
  const float* observations() const override { return obs_.data(); }
  const float* rewards() const override { return rewards_.data(); }
  const uint8_t* terminated() const override { return terminated_.data(); }
  const uint8_t* truncated() const override { return truncated_.data(); }
  const float* final_observation(int i) const override { return &final_obs_[i]; }
  EpisodeEnd episode_end(int i) const override { return ends_[i]; }
  std::vector<uint64_t> rng_state() const override;
  void set_rng_state(const std::vector<uint64_t>& state) override;

 private:
  float draw_obs(int i);

  Probe probe_;
  int n_;
  int horizon_;
  std::vector<Rng> rngs_;
  std::vector<float> obs_, final_obs_, rewards_;
  std::vector<uint8_t> terminated_, truncated_;
  std::vector<int> t_;
  std::vector<double> returns_;
  std::vector<EpisodeEnd> ends_;
};

}  // namespace parkrl
