#include "trainer/parking_batch_env.h"

namespace parkrl {

EpisodeEnd ParkingBatchEnv::episode_end(int i) const {
  const StepInfo& info = vec_->info(i);
  return {info.episode_return, info.episode_length, info.success, info.collision || info.out_of_bounds,
          info.level};
}

std::vector<uint64_t> ParkingBatchEnv::rng_state() const {
  std::vector<uint64_t> s;
  for (int i = 0; i < vec_->num_envs(); ++i)
    for (uint64_t w : vec_->env(i).rng_state()) s.push_back(w);
  return s;
}

void ParkingBatchEnv::set_rng_state(const std::vector<uint64_t>& s) {
  for (int i = 0; i < vec_->num_envs(); ++i) vec_->env(i).set_rng_state({s[4 * i], s[4 * i + 1], s[4 * i + 2], s[4 * i + 3]});
}

std::unique_ptr<ParkingBatchEnv> make_training_env(const EnvConfig& config, std::shared_ptr<const ScenarioSampler> sampler,
                                                   int envs, uint64_t seed, int threads) {
  auto vec = std::make_unique<VecEnv>(config, std::move(sampler), envs, seed, threads);
  vec->set_prefetch(vec->threads() >= 2);
  return std::make_unique<ParkingBatchEnv>(std::move(vec));
}

}  // namespace parkrl
