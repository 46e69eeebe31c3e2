#include "trainer/stats/stats.h"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.h"

namespace parkrl {

double mean(std::span<const double> x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double sample_std(std::span<const double> x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

Interval normal_mean_ci(std::span<const double> x, double z) {
  const double m = mean(x);
  const double half = x.size() < 2 ? 0.0 : z * sample_std(x) / std::sqrt(static_cast<double>(x.size()));
  return {m - half, m + half};
}

namespace {

// Percentiles of sorted bootstrap statistics (linear interpolation, as numpy).
Interval percentile_interval(std::vector<double>& stats, double level) {
  std::sort(stats.begin(), stats.end());
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(stats.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(pos));
    const size_t j = std::min(i + 1, stats.size() - 1);
    return stats[i] + (pos - static_cast<double>(i)) * (stats[j] - stats[i]);
  };
  const double tail = 0.5 * (1.0 - level);
  return {at(tail), at(1.0 - tail)};
}

double resampled_mean(std::span<const double> x, Rng& rng) {
  double s = 0.0;
  for (size_t k = 0; k < x.size(); ++k) s += x[rng.uniform_index(x.size())];
  return s / static_cast<double>(x.size());
}

}  // namespace

Interval bootstrap_mean_ci(std::span<const double> x, double level, int resamples, uint64_t seed) {
  if (x.empty()) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  Rng rng(seed);
  std::vector<double> stats(static_cast<size_t>(std::max(resamples, 1)));
  for (double& s : stats) s = resampled_mean(x, rng);
  return percentile_interval(stats, level);
}

Interval bootstrap_difference_ci(std::span<const double> a, std::span<const double> b, double level, int resamples,
                                 uint64_t seed) {
  if (a.empty() || b.empty()) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  Rng rng(seed);
  std::vector<double> stats(static_cast<size_t>(std::max(resamples, 1)));
  for (double& s : stats) {
    const double ma = resampled_mean(a, rng);
    s = ma - resampled_mean(b, rng);
  }
  return percentile_interval(stats, level);
}

WelchTest welch_t_test(std::span<const double> a, std::span<const double> b) {
  WelchTest w;
  if (a.size() < 2 || b.size() < 2) {
    w.t = w.df = w.p = std::numeric_limits<double>::quiet_NaN();
    return w;
  }
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double va = std::pow(sample_std(a), 2) / na, vb = std::pow(sample_std(b), 2) / nb;
  const double diff = mean(a) - mean(b);
  if (va + vb == 0.0) {
    w.t = diff == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
    w.df = na + nb - 2.0;
    w.p = diff == 0.0 ? 1.0 : 0.0;
    return w;
  }
  w.t = diff / std::sqrt(va + vb);
  w.df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  const boost::math::students_t dist(w.df);
  w.p = 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(w.t)));
  return w;
}

double cohens_d(std::span<const double> a, std::span<const double> b) {
  if (a.size() + b.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double pooled = std::sqrt(((na - 1.0) * std::pow(sample_std(a), 2) + (nb - 1.0) * std::pow(sample_std(b), 2)) /
                                  (na + nb - 2.0));
  const double diff = mean(a) - mean(b);
  if (pooled == 0.0) return diff == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
  return diff / pooled;
}

double interquartile_mean(std::span<const double> x) {
  std::vector<double> v(x.begin(), x.end());
  std::sort(v.begin(), v.end());
  const size_t cut = v.size() / 4;
  return mean(std::span<const double>(v).subspan(cut, v.size() - 2 * cut));
}

double nearest_rank_quantile(std::span<const double> x, double q) {
  if (x.empty()) return 0.0;
  std::vector<double> v(x.begin(), x.end());
  std::sort(v.begin(), v.end());
  const double last = static_cast<double>(v.size() - 1);
  return v[static_cast<size_t>(std::clamp(q * last + 0.5, 0.0, last))];
}

}  // namespace parkrl
