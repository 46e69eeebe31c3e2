#include "trainer/stats/metrics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "trainer/stats/stats.h"

namespace parkrl {

EpisodeSummary summarize(const Episode& e) {
  EpisodeSummary s;
  s.outcome = e.outcome;
  s.episode_return = e.episode_return;
  s.steps = e.steps.empty() ? 0 : static_cast<int>(e.steps.size()) - 1;  // steps[0] is the start
  s.time_s = e.steps.empty() ? 0.0 : e.steps.back().time_s - e.steps.front().time_s;
  s.min_clearance_m = e.steps.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  int gear = e.steps.empty() ? 1 : e.steps.front().gear;
  for (size_t i = 0; i < e.steps.size(); ++i) {
    const EpisodeStep& st = e.steps[i];
    if (i > 0) s.path_length_m += (st.pose.position() - e.steps[i - 1].pose.position()).norm();
    if (st.gear != gear) {
      ++s.gear_changes;
      gear = st.gear;
    }
    s.min_clearance_m = std::min(s.min_clearance_m, st.clearance_m);
  }
  s.final_position_error_m = e.final_position_error_m;
  s.final_heading_error_deg = e.final_heading_error_deg;
  s.trigger_touched = e.trigger_touched;
  s.parked = e.parked;
  s.with_traffic = e.with_traffic;
  s.collision_moving = e.collision_moving;
  s.with_pedestrians = e.with_pedestrians;
  s.collision_pedestrian = e.collision_pedestrian;
  return s;
}

EvalMetrics compute_metrics(const std::vector<EpisodeSummary>& eps, uint64_t seed, int resamples) {
  // One bootstrap seed for every statistic: the same episodes are resampled
  // for each, so equal data gives equal intervals.
  auto estimate = [&](const std::function<bool(const EpisodeSummary&)>& keep,
                      const std::function<double(const EpisodeSummary&)>& value) {
    std::vector<double> x;
    for (const EpisodeSummary& e : eps)
      if (keep(e)) x.push_back(value(e));
    Estimate est;
    est.n = static_cast<int>(x.size());
    est.value = mean(x);
    const Interval ci = bootstrap_mean_ci(x, 0.95, resamples, seed);
    est.lo = ci.lo;
    est.hi = ci.hi;
    return est;
  };
  auto all = [](const EpisodeSummary&) { return true; };
  auto successes = [](const EpisodeSummary& e) { return e.success(); };
  auto rate = [&](EpisodeOutcome o) { return estimate(all, [o](const EpisodeSummary& e) { return e.outcome == o ? 1.0 : 0.0; }); };

  EvalMetrics m;
  m.episodes = static_cast<int>(eps.size());
  m.success_rate = rate(EpisodeOutcome::kSuccess);
  m.collision_rate = rate(EpisodeOutcome::kCollision);
  m.timeout_rate = rate(EpisodeOutcome::kTimeout);
  m.with_traffic = std::any_of(eps.begin(), eps.end(), [](const EpisodeSummary& e) { return e.with_traffic; });
  m.moving_collision_rate = estimate(all, [](const EpisodeSummary& e) { return e.collision_moving ? 1.0 : 0.0; });
  m.with_pedestrians = std::any_of(eps.begin(), eps.end(), [](const EpisodeSummary& e) { return e.with_pedestrians; });
  m.pedestrian_collision_rate = estimate(all, [](const EpisodeSummary& e) { return e.collision_pedestrian ? 1.0 : 0.0; });
  m.out_of_bounds_rate = rate(EpisodeOutcome::kOutOfBounds);
  m.trigger_rate = estimate(all, [](const EpisodeSummary& e) { return e.trigger_touched ? 1.0 : 0.0; });
  m.parked_rate = estimate(all, [](const EpisodeSummary& e) { return e.parked ? 1.0 : 0.0; });
  m.final_distance_m = estimate(all, [](const EpisodeSummary& e) { return e.final_position_error_m; });
  m.final_distance_success_m = estimate(successes, [](const EpisodeSummary& e) { return e.final_position_error_m; });
  m.final_heading_error_deg = estimate(all, [](const EpisodeSummary& e) { return e.final_heading_error_deg; });
  m.final_heading_error_success_deg = estimate(successes, [](const EpisodeSummary& e) { return e.final_heading_error_deg; });
  m.steps = estimate(all, [](const EpisodeSummary& e) { return static_cast<double>(e.steps); });
  m.time_s = estimate(all, [](const EpisodeSummary& e) { return e.time_s; });
  m.path_length_m = estimate(all, [](const EpisodeSummary& e) { return e.path_length_m; });
  m.gear_changes = estimate(all, [](const EpisodeSummary& e) { return static_cast<double>(e.gear_changes); });
  m.min_clearance_m = estimate(all, [](const EpisodeSummary& e) { return e.min_clearance_m; });
  m.episode_return = estimate(all, [](const EpisodeSummary& e) { return e.episode_return; });
  return m;
}

}  // namespace parkrl
