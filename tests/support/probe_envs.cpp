#include "support/probe_envs.h"

#include <algorithm>

namespace parkrl {

ProbeEnv::ProbeEnv(Probe probe, int num_envs, uint64_t seed, int horizon)
    : probe_(probe), n_(num_envs), horizon_(horizon) {
  for (int i = 0; i < n_; ++i) rngs_.push_back(Rng::stream(seed, i));
  obs_.assign(n_, 0.0f);
  final_obs_ = rewards_ = obs_;
  terminated_.assign(n_, 0);
  truncated_.assign(n_, 0);
  t_.assign(n_, 0);
  returns_.assign(n_, 0.0);
  ends_.assign(n_, EpisodeEnd{});
}

float ProbeEnv::draw_obs(int i) {
  switch (probe_) {
    case Probe::kObsReward:
    case Probe::kObsActionReward: return rngs_[i].bernoulli(0.5) ? 1.0f : -1.0f;
    case Probe::kIdentity: return static_cast<float>(rngs_[i].uniform(-1.0, 1.0));
    default: return 0.0f;
  }
}

void ProbeEnv::reset() {
  for (int i = 0; i < n_; ++i) {
    obs_[i] = draw_obs(i);
    t_[i] = 0;
    returns_[i] = 0.0;
  }
}

void ProbeEnv::step(const float* actions) {
  for (int i = 0; i < n_; ++i) {
    const float a = std::clamp(actions[i], -1.0f, 1.0f);
    float r = 0.0f;
    bool done = true;
    bool cut = false;
    switch (probe_) {
      case Probe::kConstant: r = 1.0f; break;
      case Probe::kObsReward: r = obs_[i]; break;
      case Probe::kTwoStep:
        if (t_[i] == 0) {
          done = false;
          obs_[i] = 1.0f;
        } else {
          r = 1.0f;
        }
        break;
      case Probe::kActionReward: r = a > 0.0f ? 1.0f : -1.0f; break;
      case Probe::kObsActionReward: r = a * obs_[i] > 0.0f ? 1.0f : -1.0f; break;
      case Probe::kIdentity: r = -(a - obs_[i]) * (a - obs_[i]); break;
      case Probe::kTimeout:
        r = 1.0f;
        done = false;
        cut = t_[i] + 1 >= horizon_;
        break;
    }
    ++t_[i];
    returns_[i] += r;
    rewards_[i] = r;
    terminated_[i] = done;
    truncated_[i] = cut;
    if (done || cut) {
      final_obs_[i] = obs_[i];
      ends_[i] = {returns_[i], t_[i], r > 0.0f, false, "probe"};
      obs_[i] = draw_obs(i);
      t_[i] = 0;
      returns_[i] = 0.0;
    }
  }
}

std::vector<uint64_t> ProbeEnv::rng_state() const {
  std::vector<uint64_t> s;
  for (const Rng& r : rngs_)
    for (uint64_t w : r.state()) s.push_back(w);
  return s;
}

void ProbeEnv::set_rng_state(const std::vector<uint64_t>& s) {
  for (int i = 0; i < n_; ++i) rngs_[i].set_state({s[4 * i], s[4 * i + 1], s[4 * i + 2], s[4 * i + 3]});
}

}  // namespace parkrl
