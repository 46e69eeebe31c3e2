#include "trainer/stats/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "core/rng.h"
#include "trainer/io/progress_log.h"
#include "trainer/stats/stats.h"

namespace parkrl {

std::vector<double> RunGroup::returns() const {
  std::vector<double> x;
  for (const MetricsFile& r : runs) x.insert(x.end(), r.returns.begin(), r.returns.end());
  return x;
}

std::vector<double> RunGroup::successes() const {
  std::vector<double> x;
  for (const MetricsFile& r : runs) x.insert(x.end(), r.successes.begin(), r.successes.end());
  return x;
}

MetricsFile load_run_file(const std::string& path) {
  if (std::filesystem::path(path).extension() != ".csv") return load_metrics_file(path);
  const ProgressLog log = read_progress_log(path);
  MetricsFile f;
  f.path = path;
  f.run = std::filesystem::path(path).parent_path().string();
  f.returns = log.column("return_mean");
  f.successes = log.column("success_rate");
  f.success_rate = mean(f.successes);
  f.collision_rate = log.has("collision_rate") ? mean(log.column("collision_rate")) : NAN;
  f.final_distance_m = NAN;
  f.steps_per_episode = log.has("length_mean") ? mean(log.column("length_mean")) : NAN;
  const TrainingTime t = training_time(log);
  f.training_steps = t.steps;
  f.training_wall_s = t.wall_s;
  return f;
}

LabelledPath parse_labelled_path(const std::string& arg) {
  const size_t eq = arg.find('=');
  LabelledPath r{eq == std::string::npos ? "" : arg.substr(0, eq), eq == std::string::npos ? arg : arg.substr(eq + 1)};
  if (r.label.empty()) {
    // runs/NAME/eval/metrics.json -> NAME; runs/NAME/progress.csv -> NAME
    std::filesystem::path p = std::filesystem::path(r.path).parent_path();
    if (p.filename() != "" && std::filesystem::path(r.path).extension() != ".csv") p = p.parent_path();
    r.label = p.filename().string().empty() ? r.path : p.filename().string();
  }
  return r;
}

std::vector<RunGroup> group_run_files(const std::vector<std::string>& args) {
  std::vector<RunGroup> groups;
  // One kind of sample for all: per-episode returns of an evaluation and the
  // logged window means of training are different quantities.
  auto is_log = [](const std::string& path) { return std::filesystem::path(path).extension() == ".csv"; };
  const std::string first = args.empty() ? std::string() : parse_labelled_path(args.front()).path;
  for (const std::string& arg : args) {
    const LabelledPath run = parse_labelled_path(arg);
    if (is_log(run.path) != is_log(first)) {
      throw InputError(run.path + ": a " + (is_log(run.path) ? "training log" : "metrics file") + " compared with " +
                       (is_log(first) ? "training logs" : "metrics files") + " (" + first +
                       "); compare one kind: metrics.json files or progress.csv files");
    }
    MetricsFile f = load_run_file(run.path);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const RunGroup& g) { return g.label == run.label; });
    if (it == groups.end()) {
      groups.push_back({run.label, {}});
      it = groups.end() - 1;
    }
    it->runs.push_back(std::move(f));
  }
  return groups;
}

PairComparison compare_groups(const RunGroup& a, const RunGroup& b, uint64_t seed) {
  PairComparison c;
  c.a = a.label;
  c.b = b.label;
  const std::vector<double> ra = a.returns(), rb = b.returns();
  const WelchTest w = welch_t_test(ra, rb);
  c.welch_t = w.t;
  c.welch_df = w.df;
  c.welch_p = w.p;
  c.cohens_d = cohens_d(ra, rb);
  const std::vector<double> sa = a.successes(), sb = b.successes();
  c.success_difference = mean(sa) - mean(sb);
  const Interval ci = bootstrap_difference_ci(sa, sb, 0.95, 2000, seed);
  c.success_difference_lo = ci.lo;
  c.success_difference_hi = ci.hi;
  return c;
}

namespace {
std::string num(double v, const char* f = "%.2f") {
  if (!std::isfinite(v)) return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : "-";
  char b[48];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}
}  // namespace

std::string comparison_markdown(const std::vector<RunGroup>& groups, const std::vector<PairComparison>& pairs) {
  // The paper's deployment columns first (docs/rarlap/paper.md), then parkrl's.
  std::string out =
      "| group | runs | success % (95 % CI) | collision % | final distance (m) | training time (min) | steps/episode | "
      "return | IQM success % across runs | IQM return across runs | samples |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  uint64_t stream = 0;
  for (const RunGroup& g : groups) {
    std::vector<double> succ_runs, ret_runs, coll, dist, steps, minutes;
    for (const MetricsFile& r : g.runs) {
      succ_runs.push_back(r.success_rate);
      ret_runs.push_back(mean(r.returns));
      coll.push_back(r.collision_rate);
      dist.push_back(r.final_distance_m);
      steps.push_back(r.steps_per_episode);
      if (r.training_wall_s >= 0) minutes.push_back(r.training_wall_s / 60.0);
    }
    const std::vector<double> s = g.successes();
    const Interval ci = bootstrap_mean_ci(s, 0.95, 2000, Rng::stream(0xc0ffee, stream++).next_u64());
    out += "| " + g.label + " | " + std::to_string(g.runs.size()) + " | " + num(100 * mean(s), "%.1f") + " (" +
           num(100 * ci.lo, "%.1f") + "-" + num(100 * ci.hi, "%.1f") + ") | " + num(100 * mean(coll), "%.1f") + " | " +
           num(mean(dist), "%.3f") + " | " + num(minutes.empty() ? NAN : mean(minutes), "%.2f") + " | " +
           num(mean(steps), "%.0f") + " | " + num(mean(g.returns()), "%.1f") + " | " +
           num(100 * interquartile_mean(succ_runs), "%.1f") + " | " + num(interquartile_mean(ret_runs), "%.1f") + " | " +
           std::to_string(s.size()) + " |\n";
  }
  if (!pairs.empty()) {
    out += "\n| comparison (returns) | Welch t | df | p (two-sided) | Cohen's d | success difference, pp (95 % CI) |\n"
           "|---|---|---|---|---|---|\n";
    for (const PairComparison& p : pairs) {
      out += "| " + p.a + " vs " + p.b + " | " + num(p.welch_t) + " | " + num(p.welch_df, "%.1f") + " | " +
             num(p.welch_p, "%.3g") + " | " + num(p.cohens_d) + " | " + num(100 * p.success_difference, "%.1f") + " (" +
             num(100 * p.success_difference_lo, "%.1f") + " to " + num(100 * p.success_difference_hi, "%.1f") + ") |\n";
    }
  }
  return out;
}

}  // namespace parkrl
