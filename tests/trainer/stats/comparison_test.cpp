// Groups of runs compared: labels, pooling, the success difference and the
// Welch test's direction, on metrics files with known contents.
#include "trainer/stats/comparison.h"

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "test_paths.h"

namespace parkrl {
namespace {

// A metrics.json with the given returns; successes where the return is positive.
std::string write_run(const std::filesystem::path& dir, const std::vector<double>& returns) {
  std::vector<EpisodeSummary> eps;
  for (double r : returns) {
    EpisodeSummary s;
    s.episode_return = r;
    s.outcome = r > 0 ? EpisodeOutcome::kSuccess : EpisodeOutcome::kTimeout;
    s.steps = 10;
    eps.push_back(s);
  }
  MetricsContext c;
  c.run = dir.string();
  std::filesystem::create_directories(dir / "eval");
  const std::string path = (dir / "eval" / "metrics.json").string();
  write_text_file_atomic(path, metrics_to_json(compute_metrics(eps, 1, 100), eps, c));
  return path;
}

TEST(Comparison, LabelsComeFromTheArgumentOrTheRunFolder) {
  EXPECT_EQ(parse_labelled_path("mar=runs/a_s1/eval/metrics.json").label, "mar");
  EXPECT_EQ(parse_labelled_path("mar=runs/a_s1/eval/metrics.json").path, "runs/a_s1/eval/metrics.json");
  EXPECT_EQ(parse_labelled_path("runs/a_s1/eval/metrics.json").label, "a_s1");
  EXPECT_EQ(parse_labelled_path("runs/a_s1/progress.csv").label, "a_s1");
}

TEST(Comparison, GroupsPoolTheirRunsAndTheDifferenceHasTheRightSign) {
  const auto dir = test::temp_dir("comparison");
  const std::string good1 = write_run(dir / "good_s1", {5, 6, 7, -1});
  const std::string good2 = write_run(dir / "good_s2", {6, 7, 8, 9});
  const std::string bad = write_run(dir / "bad_s1", {-5, -6, 1, -7});
  const std::vector<RunGroup> groups = group_run_files({"good=" + good1, "bad=" + bad, "good=" + good2});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].label, "good");  // in the order the labels first appear
  EXPECT_EQ(groups[0].runs.size(), 2u);
  EXPECT_EQ(groups[0].returns().size(), 8u);
  const PairComparison c = compare_groups(groups[0], groups[1], 3);
  EXPECT_NEAR(c.success_difference, 7.0 / 8.0 - 1.0 / 4.0, 1e-12);
  EXPECT_LE(c.success_difference_lo, c.success_difference);
  EXPECT_GE(c.success_difference_hi, c.success_difference);
  EXPECT_GT(c.welch_t, 0.0);
  EXPECT_LT(c.welch_p, 0.01);
  EXPECT_GT(c.cohens_d, 1.0);
  const std::string md = comparison_markdown(groups, {c});
  EXPECT_NE(md.find("| good | 2 | 87.5 ("), std::string::npos) << md;
  EXPECT_NE(md.find("| good vs bad |"), std::string::npos) << md;
}

TEST(Comparison, AMetricsFileIsNotComparedWithATrainingLog) {
  const auto dir = test::temp_dir("comparison_kinds");
  const std::string metrics = write_run(dir / "a", {1, 2});
  const std::string log = (dir / "b" / "progress.csv").string();
  EXPECT_EQ(test::message_of([&] { group_run_files({metrics, log}); }),
            log + ": a training log compared with metrics files (" + metrics +
                "); compare one kind: metrics.json files or progress.csv files");
}

TEST(Comparison, AMissingFileIsBadInputNamingIt) {
  const std::string missing = (test::temp_dir("comparison_missing") / "nothing.json").string();
  EXPECT_NE(test::message_of([&] { group_run_files({missing}); }).find(missing), std::string::npos);
}

}  // namespace
}  // namespace parkrl
