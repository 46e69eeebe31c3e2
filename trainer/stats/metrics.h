// Evaluation metrics of a list of episodes: rates and means with 95 %
// percentile-bootstrap intervals (seeded), in the units of their names.
// Pure functions of recorded Episodes; JSON and Markdown in
// trainer/stats/metrics_report.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/episode.h"

namespace parkrl {

// What one episode amounts to.
struct EpisodeSummary {
  EpisodeOutcome outcome = EpisodeOutcome::kRunning;
  double episode_return = 0.0;
  int steps = 0;                    // decisions
  double time_s = 0.0;              // simulated
  double path_length_m = 0.0;       // of the body centre
  int gear_changes = 0;             // forward <-> reverse
  double min_clearance_m = 0.0;     // footprint to the nearest static over the episode
  double final_position_error_m = 0.0;  // to the slot centre (the paper's "final distance")
  double final_heading_error_deg = 0.0;
  bool trigger_touched = false;     // the paper's criterion at the end
  bool parked = false;              // the strict criterion at the end
  bool with_traffic = false;        // the scenario had moving traffic
  bool collision_moving = false;    // ended by a collision with it
  bool with_pedestrians = false;    // its traffic had pedestrians
  bool collision_pedestrian = false;  // ended by a collision with one
  bool success() const { return outcome == EpisodeOutcome::kSuccess; }
};

EpisodeSummary summarize(const Episode& episode);

// A statistic over episodes: its value, 95 % interval and the episodes it is over.
struct Estimate {
  double value = 0.0;  // NaN when n == 0
  double lo = 0.0;
  double hi = 0.0;
  int n = 0;
};

struct EvalMetrics {
  int episodes = 0;
  Estimate success_rate, collision_rate, timeout_rate, out_of_bounds_rate;
  // Collisions with moving traffic (a part of collision_rate); reported
  // only when some episode's scenario had traffic.
  bool with_traffic = false;
  Estimate moving_collision_rate;
  // Of those, with pedestrians; reported only when some episode had them.
  bool with_pedestrians = false;
  Estimate pedestrian_collision_rate;
  Estimate trigger_rate;  // the paper's 0.4 m trigger touched at the end
  Estimate parked_rate;   // the strict criterion: inside, aligned, stopped
  Estimate final_distance_m;              // all episodes (the paper's column)
  Estimate final_distance_success_m;      // successes only
  Estimate final_heading_error_deg, final_heading_error_success_deg;
  Estimate steps, time_s, path_length_m, gear_changes, min_clearance_m, episode_return;
};

// `seed` seeds the bootstrap; `resamples` >= 1.
EvalMetrics compute_metrics(const std::vector<EpisodeSummary>& episodes, uint64_t seed, int resamples = 2000);

}  // namespace parkrl
