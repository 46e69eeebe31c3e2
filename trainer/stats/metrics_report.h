// EvalMetrics as JSON ("parkrl.metrics.v1": top-level rates in [0, 1], every
// statistic with its 95 % interval, and the per-episode values that
// `parkrl compare` tests on) and as a Markdown table.
#pragma once

#include <string>
#include <vector>

#include "trainer/stats/metrics.h"

namespace parkrl {

struct MetricsContext {
  std::string run;            // the run folder evaluated
  std::string scenario_file;
  uint64_t seed = 0;
  bool deterministic = true;
  std::string control;        // rarlap | full: which success criterion the env used
  int64_t training_steps = -1;     // from the run's progress.csv; -1 unknown
  double training_wall_s = -1.0;
  double imitation_wall_s = 0.0;   // before the steps, from imitation.csv (0: none)
  // What the evaluation changed from the run's own settings, as its flags
  // (for example "--mask slot_speed_margin_s=0.04"); empty: nothing.
  std::string settings;
};

std::string metrics_to_json(const EvalMetrics& m, const std::vector<EpisodeSummary>& episodes, const MetricsContext& c);
std::string metrics_to_markdown(const EvalMetrics& m, const MetricsContext& c);

// Per-episode values read back from a metrics.json, for comparisons.
struct MetricsFile {
  std::string path;
  std::string run;
  double success_rate = 0.0;
  double collision_rate = 0.0;
  double final_distance_m = 0.0;
  double steps_per_episode = 0.0;
  int64_t training_steps = -1;
  double training_wall_s = -1.0;
  std::vector<double> returns;
  std::vector<double> successes;  // 1 or 0 per episode
};
// InputError naming the file for a missing, malformed or empty file.
MetricsFile load_metrics_file(const std::string& path);

}  // namespace parkrl
