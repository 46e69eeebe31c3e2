// Running mean and variance (double), mergeable across workers (Chan et al.
// 1979's parallel update), as the observation normaliser and the reward
// scaler use them. Not thread-safe.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace parkrl {

class RunningMeanStd {
 public:
  explicit RunningMeanStd(int size = 0) : mean_(size, 0.0), var_(size, 1.0) {}

  int size() const { return static_cast<int>(mean_.size()); }
  double count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& var() const { return var_; }

  // Adds a batch of `n` rows of size() values (row-major).
  void update(const float* rows, int n) {
    if (n <= 0) return;
    const int d = size();
    std::vector<double> bm(d, 0.0), bv(d, 0.0);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < d; ++k) bm[k] += rows[static_cast<size_t>(i) * d + k];
    for (int k = 0; k < d; ++k) bm[k] /= n;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < d; ++k) {
        const double e = rows[static_cast<size_t>(i) * d + k] - bm[k];
        bv[k] += e * e;
      }
    for (int k = 0; k < d; ++k) bv[k] /= n;
    merge(bm, bv, n);
  }

  // Adds one sample of a one-dimensional statistic.
  void update_one(double x) {
    const double total = count_ + 1.0;
    const double delta = x - mean_[0];
    var_[0] = (var_[0] * count_ + delta * delta * count_ / total) / total;
    mean_[0] += delta / total;
    count_ = total;
  }

  // Merges another set of moments (mean, population variance, count).
  void merge(const std::vector<double>& other_mean, const std::vector<double>& other_var, double other_count) {
    if (other_count <= 0.0) return;
    const double total = count_ + other_count;
    for (int k = 0; k < size(); ++k) {
      const double delta = other_mean[k] - mean_[k];
      const double m2 = var_[k] * count_ + other_var[k] * other_count + delta * delta * count_ * other_count / total;
      mean_[k] += delta * other_count / total;
      var_[k] = m2 / total;
    }
    count_ = total;
  }

  // (x - mean) / sqrt(var + eps), clipped to +-clip.
  void normalize(const float* in, float* out, int n, double clip, double eps = 1e-8) const {
    const int d = size();
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < d; ++k) {
        const size_t j = static_cast<size_t>(i) * d + k;
        const double z = (in[j] - mean_[k]) / std::sqrt(var_[k] + eps);
        out[j] = static_cast<float>(std::clamp(z, -clip, clip));
      }
  }

  // normalize() when `enabled`, else a plain copy of the n rows.
  void normalize_if(bool enabled, const float* in, float* out, int n, double clip) const {
    if (enabled) {
      normalize(in, out, n, clip);
    } else {
      std::copy(in, in + static_cast<size_t>(n) * size(), out);
    }
  }

  void set(std::vector<double> mean, std::vector<double> var, double count) {
    mean_ = std::move(mean);
    var_ = std::move(var);
    count_ = count;
  }

 private:
  std::vector<double> mean_, var_;
  double count_ = 1e-4;  // CleanRL/SB3's epsilon count
};

}  // namespace parkrl
