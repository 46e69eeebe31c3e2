#include "env/stall_escape.h"

#include <algorithm>

namespace parkrl {

namespace {
// Apart from the streams the env, the scanner and sampled evaluation draw.
constexpr uint64_t kEscapeStream = 0x5ca1'e5c0ULL;
}  // namespace

void StallEscape::reset(const ParkingEnv& env) {
  rng_ = Rng::stream(env.episode().scenario_seed, kEscapeStream);
  centres_m_.clear();
  escape_left_ = 0;
  escapes_ = 0;
  inner_.reset(env);
}

bool StallEscape::stalled() const {
  const int n = static_cast<int>(centres_m_.size());
  if (n <= config_.window_steps) return false;
  const Vec2& then = centres_m_[n - 1 - config_.window_steps];
  const double r2 = config_.radius_m * config_.radius_m;
  for (int i = n - config_.window_steps; i < n; ++i) {
    if ((centres_m_[i] - then).squaredNorm() > r2) return false;
  }
  return true;
}

void StallEscape::act(const ParkingEnv& env, const float* observation, float* action) {
  inner_.act(env, observation, action);
  if (escape_left_ == 0) {
    centres_m_.push_back(env.world().state().pose.position());
    if (!stalled()) return;
    escape_left_ = config_.escape_steps;
    ++escapes_;
    centres_m_.clear();  // the next stall is measured from the escape's end
  }
  --escape_left_;
  const EnvSpec& spec = env.spec();
  for (int k = 0; k < spec.action_size; ++k) {
    const double noisy = action[k] + config_.noise * rng_.normal();
    action[k] = static_cast<float>(std::clamp(noisy, double{spec.action_low[k]}, double{spec.action_high[k]}));
  }
}

}  // namespace parkrl
