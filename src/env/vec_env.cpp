#include "env/vec_env.h"

#include <algorithm>
#include <exception>

#include "core/error.h"
#include "core/threads.h"

namespace parkrl {

VecEnv::VecEnv(const EnvConfig& config, std::shared_ptr<const ScenarioSampler> sampler, int num_envs, uint64_t seed,
               int threads) {
  if (num_envs < 1) throw InputError("env: the number of environments must be >= 1");
  threads_ = resolve_threads(threads);
  threads_ = std::min(threads_, num_envs);
  for (int i = 0; i < num_envs; ++i) envs_.push_back(std::make_unique<ParkingEnv>(config, sampler, seed, i));
  obs_size_ = spec().observation_size;
  action_size_ = spec().action_size;
  obs_.assign(static_cast<size_t>(num_envs) * obs_size_, 0.0f);
  final_obs_ = obs_;
  rewards_.assign(num_envs, 0.0f);
  terminated_.assign(num_envs, 0);
  truncated_.assign(num_envs, 0);
  infos_.assign(num_envs, StepInfo{});
  finished_.resize(num_envs);
}

// Runs f(i) for every env on the pool; the first exception is rethrown here.
template <typename F>
void VecEnv::for_each_env(F&& f) {
  const int n = num_envs();
  std::vector<std::exception_ptr> errors(n);
  // Dynamic: an env that plans inside step holds only its own thread
  // (docs/architecture.md, "Threads over envs"); each env writes its own slots.
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
  for (int i = 0; i < n; ++i) {
    try {
      f(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

void VecEnv::reset() {
  for_each_env([this](int i) {
    envs_[i]->reset(obs_.data() + static_cast<size_t>(i) * obs_size_);
    if (prefetch_) prefetch_->request(i);
  });
}

void VecEnv::step(const float* actions) {
  for_each_env([this, actions](int i) {
    float* obs = obs_.data() + static_cast<size_t>(i) * obs_size_;
    ParkingEnv& env = *envs_[i];
    const StepResult r = env.step(actions + static_cast<size_t>(i) * action_size_, obs);
    rewards_[i] = r.reward;
    terminated_[i] = r.terminated;
    truncated_[i] = r.truncated;
    infos_[i] = r.info;
    if (r.terminated || r.truncated) {
      std::copy(obs, obs + obs_size_, final_obs_.data() + static_cast<size_t>(i) * obs_size_);
      if (recording_) finished_[i].push_back(env.episode());
      env.reset(obs);
      if (prefetch_) prefetch_->request(i);
    }
  });
}

void VecEnv::set_prefetch(bool on) {
  if (!on) {
    prefetch_.reset();
    return;
  }
  if (prefetch_) return;
  std::vector<ParkingEnv*> envs;
  for (auto& env : envs_) envs.push_back(env.get());
  prefetch_ = std::make_unique<EpisodePrefetch>(std::move(envs));
  for (int i = 0; i < num_envs(); ++i) prefetch_->request(i);
}

void VecEnv::set_recording(bool on) {
  recording_ = on;
  for (auto& env : envs_) env->set_recording(on);
}

std::vector<Episode> VecEnv::take_finished_episodes() {
  std::vector<Episode> all;
  for (auto& list : finished_) {
    for (Episode& e : list) all.push_back(std::move(e));
    list.clear();
  }
  return all;
}

}  // namespace parkrl
