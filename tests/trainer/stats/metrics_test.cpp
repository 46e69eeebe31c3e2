// Evaluation metrics against hand-computed values; the statistics against
// reference values computed independently.
#include "trainer/stats/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "trainer/stats/stats.h"

namespace parkrl {
namespace {

EpisodeStep step_at(double t, double x, double y, int gear, double clearance) {
  EpisodeStep s;
  s.time_s = t;
  s.pose = {x, y, 0.0};
  s.gear = gear;
  s.clearance_m = clearance;
  return s;
}

TEST(Metrics, SummaryOfAHandBuiltEpisode) {
  Episode e;
  e.outcome = EpisodeOutcome::kSuccess;
  e.episode_return = 12.5;
  e.final_position_error_m = 0.3;
  e.final_heading_error_deg = 2.0;
  e.parked = true;
  // 3-4-5 forward, then 2 m back in reverse, then forward 1 m: two gear changes.
  e.steps = {step_at(0.0, 0, 0, 1, 2.0), step_at(0.1, 3, 4, 1, 1.5), step_at(0.2, 1, 4, -1, 0.4), step_at(0.3, 2, 4, 1, 0.9)};
  const EpisodeSummary s = summarize(e);
  EXPECT_EQ(s.steps, 3);
  EXPECT_NEAR(s.time_s, 0.3, 1e-12);
  EXPECT_NEAR(s.path_length_m, 5.0 + 2.0 + 1.0, 1e-12);
  EXPECT_EQ(s.gear_changes, 2);
  EXPECT_DOUBLE_EQ(s.min_clearance_m, 0.4);
  EXPECT_TRUE(s.success());
  EXPECT_TRUE(s.parked);
}

EpisodeSummary make(EpisodeOutcome o, double ret, int steps, double dist, double head) {
  EpisodeSummary s;
  s.outcome = o;
  s.episode_return = ret;
  s.steps = steps;
  s.final_position_error_m = dist;
  s.final_heading_error_deg = head;
  s.trigger_touched = o == EpisodeOutcome::kSuccess;
  return s;
}

TEST(Metrics, RatesAndMeansEqualHandComputedValues) {
  const std::vector<EpisodeSummary> eps = {
      make(EpisodeOutcome::kSuccess, 100, 10, 0.2, 1.0),   make(EpisodeOutcome::kSuccess, 90, 12, 0.4, 3.0),
      make(EpisodeOutcome::kCollision, -50, 5, 4.0, 30.0), make(EpisodeOutcome::kTimeout, -10, 300, 6.0, 90.0),
      make(EpisodeOutcome::kOutOfBounds, -50, 7, 10.0, 45.0)};
  const EvalMetrics m = compute_metrics(eps, 7);
  EXPECT_EQ(m.episodes, 5);
  EXPECT_DOUBLE_EQ(m.success_rate.value, 0.4);
  EXPECT_DOUBLE_EQ(m.collision_rate.value, 0.2);
  EXPECT_DOUBLE_EQ(m.timeout_rate.value, 0.2);
  EXPECT_DOUBLE_EQ(m.out_of_bounds_rate.value, 0.2);
  EXPECT_DOUBLE_EQ(m.trigger_rate.value, 0.4);
  EXPECT_NEAR(m.final_distance_m.value, (0.2 + 0.4 + 4 + 6 + 10) / 5, 1e-12);
  EXPECT_NEAR(m.final_distance_success_m.value, 0.3, 1e-12);
  EXPECT_EQ(m.final_distance_success_m.n, 2);
  EXPECT_NEAR(m.final_heading_error_success_deg.value, 2.0, 1e-12);
  EXPECT_NEAR(m.steps.value, (10 + 12 + 5 + 300 + 7) / 5.0, 1e-12);
  EXPECT_NEAR(m.episode_return.value, (100 + 90 - 50 - 10 - 50) / 5.0, 1e-12);
  // Intervals: ordered, around the value, inside [0, 1] for rates.
  for (const Estimate* e : {&m.success_rate, &m.collision_rate, &m.final_distance_m, &m.episode_return}) {
    EXPECT_LE(e->lo, e->value);
    EXPECT_GE(e->hi, e->value);
  }
  EXPECT_GE(m.success_rate.lo, 0.0);
  EXPECT_LE(m.success_rate.hi, 1.0);
  // No successes: the success-only means are NaN (null in JSON), not 0.
  const EvalMetrics none = compute_metrics({eps[2], eps[3]}, 7);
  EXPECT_TRUE(std::isnan(none.final_distance_success_m.value));
  EXPECT_EQ(none.final_distance_success_m.n, 0);
}

TEST(Stats, WelchTestEqualsReferenceValues) {
  // Wikipedia's Welch example 1; reference t, df and p computed with the
  // textbook formulas and a numerical integral of Student's t density.
  const std::vector<double> a = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1, 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
  const std::vector<double> b = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0, 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
  const WelchTest w = welch_t_test(a, b);
  EXPECT_NEAR(w.t, -2.4553563983, 1e-9);
  EXPECT_NEAR(w.df, 24.9885292902, 1e-8);
  EXPECT_NEAR(w.p, 0.0213780015, 1e-7);
  EXPECT_NEAR(cohens_d(a, b), -0.8965693907, 1e-9);
  // Swapping the samples flips t and d, keeps p.
  const WelchTest r = welch_t_test(b, a);
  EXPECT_NEAR(r.t, -w.t, 1e-12);
  EXPECT_NEAR(r.p, w.p, 1e-12);
  // Degenerate samples.
  EXPECT_TRUE(std::isnan(welch_t_test(std::vector<double>{1.0}, b).t));
  const std::vector<double> c = {2.0, 2.0, 2.0};
  EXPECT_EQ(welch_t_test(c, c).p, 1.0);
}

TEST(Stats, InterquartileMeanAndBootstrap) {
  // n = 8: two cut from each end.
  EXPECT_DOUBLE_EQ(interquartile_mean(std::vector<double>{100, 1, 2, 3, 4, 5, 6, -100}), (2 + 3 + 4 + 5) / 4.0);
  // n = 3: nothing cut (floor(3 / 4) = 0), as scipy's trim_mean.
  EXPECT_DOUBLE_EQ(interquartile_mean(std::vector<double>{1, 2, 6}), 3.0);
  // Nearest rank of the sorted values: rank round(q (n - 1)).
  const std::vector<double> r = {5, 1, 4, 2, 3};
  EXPECT_EQ(nearest_rank_quantile(r, 0.0), 1.0);
  EXPECT_EQ(nearest_rank_quantile(r, 0.5), 3.0);
  EXPECT_EQ(nearest_rank_quantile(r, 0.6), 3.0);  // rank 2.4 -> 2
  EXPECT_EQ(nearest_rank_quantile(r, 0.99), 5.0);
  EXPECT_EQ(nearest_rank_quantile(std::vector<double>{}, 0.5), 0.0);
  const std::vector<double> x = {0, 1, 0, 1, 1, 1, 0, 1, 1, 1};
  const Interval a = bootstrap_mean_ci(x, 0.95, 2000, 3), b = bootstrap_mean_ci(x, 0.95, 2000, 3);
  EXPECT_EQ(a.lo, b.lo);  // seeded: the same bytes
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 0.7);
  EXPECT_GT(a.hi, 0.7);
  EXPECT_GE(a.lo, 0.2);  // a 95 % interval of 10 Bernoulli(0.7) draws is about [0.4, 1.0]
  const Interval d = bootstrap_difference_ci(x, std::vector<double>(10, 0.0), 0.95, 2000, 3);
  EXPECT_LE(d.lo, 0.7);
  EXPECT_GE(d.hi, 0.7);
  EXPECT_GT(d.lo, 0.0);
}

TEST(Stats, NormalIntervalOfTheMean) {
  // mean 2, sd 1 (n - 1), n 4: 2 +- 1.96 / 2.
  const Interval i = normal_mean_ci(std::vector<double>{1, 2, 2, 3}, 1.96);
  const double sd = std::sqrt(2.0 / 3.0);
  EXPECT_NEAR(i.lo, 2.0 - 1.96 * sd / 2.0, 1e-12);
  EXPECT_NEAR(i.hi, 2.0 + 1.96 * sd / 2.0, 1e-12);
  const Interval one = normal_mean_ci(std::vector<double>{5}, 1.96);
  EXPECT_EQ(one.lo, 5.0);
  EXPECT_EQ(one.hi, 5.0);
}

}  // namespace
}  // namespace parkrl
