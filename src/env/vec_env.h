// VecEnv: N ParkingEnvs stepped in parallel (OpenMP, dynamic schedule), with
// batched row-major observation/action arrays and auto-reset. Env i's RNG
// is seeded from (seed, i), so results do not depend on the thread count.
// Not thread-safe itself: one caller drives it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "env/episode_prefetch.h"
#include "env/parking_env.h"

namespace parkrl {

class VecEnv {
 public:
  // threads <= 0: one per core.
  VecEnv(const EnvConfig& config, std::shared_ptr<const ScenarioSampler> sampler, int num_envs, uint64_t seed,
         int threads = 0);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int threads() const { return threads_; }
  const EnvSpec& spec() const { return envs_.front()->spec(); }

  void reset();
  // `actions`: num_envs x action_size. An env whose episode ends is reset at
  // once: observations() then holds the new episode's first observation and
  // final_observation(i) the last one of the finished episode.
  void step(const float* actions);

  const float* observations() const { return obs_.data(); }
  const float* rewards() const { return rewards_.data(); }
  const uint8_t* terminated() const { return terminated_.data(); }
  const uint8_t* truncated() const { return truncated_.data(); }
  const StepInfo& info(int i) const { return infos_[i]; }
  const float* final_observation(int i) const { return final_obs_.data() + static_cast<size_t>(i) * obs_size_; }

  ParkingEnv& env(int i) { return *envs_[i]; }
  const ParkingEnv& env(int i) const { return *envs_[i]; }
  // Recording: finished episodes are kept until taken.
  void set_recording(bool on);
  // With prefetch, a background thread makes each env's next scenario while
  // its episode runs (env/episode_prefetch.h): the same bytes, less time
  // when resets plan. Off by default.
  void set_prefetch(bool on);
  std::vector<Episode> take_finished_episodes();

 private:
  template <typename F>
  void for_each_env(F&& f);

  std::vector<std::unique_ptr<ParkingEnv>> envs_;
  int threads_ = 1;
  int obs_size_ = 0;
  int action_size_ = 0;
  std::vector<float> obs_;
  std::vector<float> final_obs_;
  std::vector<float> rewards_;
  std::vector<uint8_t> terminated_;
  std::vector<uint8_t> truncated_;
  std::vector<StepInfo> infos_;
  bool recording_ = false;
  std::vector<std::vector<Episode>> finished_;  // per env, so threads do not share
  std::unique_ptr<EpisodePrefetch> prefetch_;    // after envs_: stopped before they go
};

}  // namespace parkrl
