// Comparing runs: groups of runs (one per seed) read from metrics.json files
// (per-episode returns and outcomes of `parkrl eval`) or progress.csv files
// (the logged training returns, which the paper's Welch tests used);
// Welch's t and Cohen's d on returns, the difference of success rates with a
// bootstrap interval, and interquartile means across a group's runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "trainer/stats/metrics_report.h"

namespace parkrl {

struct RunGroup {
  std::string label;
  std::vector<MetricsFile> runs;
  std::vector<double> returns() const;    // pooled over runs
  std::vector<double> successes() const;  // pooled (per episode or per logged window)
};

// A metrics.json, or a progress.csv: then each logged row is one sample of
// return_mean and success_rate. InputError naming the file otherwise.
MetricsFile load_run_file(const std::string& path);

// "label=path", or "path" with the run's folder name as the label
// (RUN/eval/metrics.json -> RUN, RUN/progress.csv -> RUN).
struct LabelledPath {
  std::string label;
  std::string path;
};
LabelledPath parse_labelled_path(const std::string& arg);

// Such arguments into groups, in the order the labels first appear.
std::vector<RunGroup> group_run_files(const std::vector<std::string>& args);

struct PairComparison {
  std::string a, b;
  double welch_t = 0.0, welch_df = 0.0, welch_p = 1.0, cohens_d = 0.0;
  double success_difference = 0.0;  // mean(a) - mean(b), in [−1, 1]
  double success_difference_lo = 0.0, success_difference_hi = 0.0;
};
PairComparison compare_groups(const RunGroup& a, const RunGroup& b, uint64_t seed);

// Markdown: a table of the groups (means, intervals, IQMs across runs) and a
// table of the comparisons.
std::string comparison_markdown(const std::vector<RunGroup>& groups, const std::vector<PairComparison>& pairs);

}  // namespace parkrl
