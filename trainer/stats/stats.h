// Statistics for evaluation and comparison: percentile bootstrap intervals,
// Welch's t-test, Cohen's d and the interquartile mean (rliable practice,
// docs/peers.md). Pure functions; the bootstrap is seeded, so a report is the same
// bytes every time.
#pragma once

#include <cstdint>
#include <span>

namespace parkrl {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

double mean(std::span<const double> x);             // NaN when empty
double sample_std(std::span<const double> x);       // n - 1 in the denominator; 0 for n < 2

// Percentile bootstrap interval of the mean at `level` (e.g. 0.95).
Interval bootstrap_mean_ci(std::span<const double> x, double level, int resamples, uint64_t seed);
// Percentile bootstrap interval of mean(a) - mean(b), the samples resampled independently.
Interval bootstrap_difference_ci(std::span<const double> a, std::span<const double> b, double level, int resamples,
                                 uint64_t seed);

// The normal interval of the mean, mean +- z * sd / sqrt(n) (z = 1.96 for
// 95 %); the mean alone for n < 2.
Interval normal_mean_ci(std::span<const double> x, double z);

struct WelchTest {
  double t = 0.0;
  double df = 0.0;   // Welch-Satterthwaite degrees of freedom
  double p = 1.0;    // two-sided
};
// Welch's unequal-variance t-test of mean(a) - mean(b). Needs two values on
// each side; equal constant samples give t = 0, p = 1.
WelchTest welch_t_test(std::span<const double> a, std::span<const double> b);

// Cohen's d with the pooled standard deviation; 0 when both are constant.
double cohens_d(std::span<const double> a, std::span<const double> b);

// Mean of the middle 50 % (scipy.stats.trim_mean(x, 0.25), as rliable):
// floor(n / 4) values cut from each end.
double interquartile_mean(std::span<const double> x);

// The value at rank round(q (n - 1)) of the sorted x (q in [0, 1]); 0 when empty.
double nearest_rank_quantile(std::span<const double> x, double q);

}  // namespace parkrl
