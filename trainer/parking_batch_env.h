// The parking VecEnv as a BatchEnv for the trainers.
#pragma once

#include <memory>

#include "env/vec_env.h"
#include "trainer/rl/batch_env.h"

namespace parkrl {

class ParkingBatchEnv : public BatchEnv {
 public:
  explicit ParkingBatchEnv(std::unique_ptr<VecEnv> vec) : vec_(std::move(vec)) {}

  int num_envs() const override { return vec_->num_envs(); }
  int observation_size() const override { return vec_->spec().observation_size; }
  int action_size() const override { return vec_->spec().action_size; }
  double control_period_s() const override { return vec_->spec().control_period_s; }
  void reset() override { vec_->reset(); }
  void step(const float* actions) override { vec_->step(actions); }
  const float* observations() const override { return vec_->observations(); }
  const float* rewards() const override { return vec_->rewards(); }
  const uint8_t* terminated() const override { return vec_->terminated(); }
  const uint8_t* truncated() const override { return vec_->truncated(); }
  const float* final_observation(int i) const override { return vec_->final_observation(i); }
  EpisodeEnd episode_end(int i) const override;
  std::vector<uint64_t> rng_state() const override;
  void set_rng_state(const std::vector<uint64_t>& state) override;
  VecEnv& vec() { return *vec_; }

 private:
  std::unique_ptr<VecEnv> vec_;
};

// Training's envs (parkrl train, parkrl bench train): `envs` ParkingEnvs on
// `threads` threads, each env's next scenario made ahead whenever there are
// two or more (VecEnv::set_prefetch: the same bytes, less time).
std::unique_ptr<ParkingBatchEnv> make_training_env(const EnvConfig& config, std::shared_ptr<const ScenarioSampler> sampler,
                                                   int envs, uint64_t seed, int threads);

}  // namespace parkrl
