// Adam (Kingma & Ba 2015) with bias correction over a flat parameter
// vector, and global gradient-norm clipping. Not thread-safe.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace parkrl {

struct AdamConfig {
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-5;  // CleanRL's PPO value (docs/peers.md); 1e-8 is the paper's default
};

class Adam {
 public:
  Adam() = default;
  Adam(int n, AdamConfig cfg) : cfg_(cfg), m_(n, 0.0f), v_(n, 0.0f) {}

  // Steps parameters [first, n): those before `first` (a frozen part) keep
  // their values and their moments, which would otherwise move them on.
  void step(float* params, const float* grads, double lr, size_t first = 0) {
    ++t_;
    const double c1 = 1.0 - std::pow(cfg_.beta1, static_cast<double>(t_));
    const double c2 = 1.0 - std::pow(cfg_.beta2, static_cast<double>(t_));
    const float b1 = static_cast<float>(cfg_.beta1), b2 = static_cast<float>(cfg_.beta2);
    const float step_size = static_cast<float>(lr / c1);
    const float inv_c2 = static_cast<float>(1.0 / c2);
    const float eps = static_cast<float>(cfg_.eps);
    const size_t n = m_.size();
    for (size_t i = first; i < n; ++i) {
      m_[i] = b1 * m_[i] + (1.0f - b1) * grads[i];
      v_[i] = b2 * v_[i] + (1.0f - b2) * grads[i] * grads[i];
      params[i] -= step_size * m_[i] / (std::sqrt(v_[i] * inv_c2) + eps);
    }
  }

  // State for checkpoints.
  std::vector<float>& m() { return m_; }
  std::vector<float>& v() { return v_; }
  int64_t& t() { return t_; }

 private:
  AdamConfig cfg_;
  std::vector<float> m_, v_;
  int64_t t_ = 0;
};

// Scales `grads` so that their global L2 norm is at most max_norm (no-op
// for max_norm <= 0). Returns the norm before clipping.
inline double clip_grad_norm(float* grads, size_t n, double max_norm) {
  double sq = 0.0;
  for (size_t i = 0; i < n; ++i) sq += static_cast<double>(grads[i]) * grads[i];
  const double norm = std::sqrt(sq);
  if (max_norm > 0.0 && norm > max_norm) {
    const float s = static_cast<float>(max_norm / (norm + 1e-6));
    for (size_t i = 0; i < n; ++i) grads[i] *= s;
  }
  return norm;
}

}  // namespace parkrl
