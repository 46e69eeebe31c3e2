// metrics.json and metrics.md: what `parkrl eval` writes reads back, and a
// damaged file is bad input naming it.
#include "trainer/stats/metrics_report.h"

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "test_paths.h"

namespace parkrl {
namespace {

std::vector<EpisodeSummary> three_episodes() {
  std::vector<EpisodeSummary> eps(3);
  eps[0].outcome = EpisodeOutcome::kSuccess;
  eps[0].episode_return = 10.0;
  eps[0].steps = 50;
  eps[0].final_position_error_m = 0.2;
  eps[1].outcome = EpisodeOutcome::kCollision;
  eps[1].episode_return = -4.0;
  eps[1].steps = 20;
  eps[1].final_position_error_m = 3.0;
  eps[2].outcome = EpisodeOutcome::kSuccess;
  eps[2].episode_return = 7.0;
  eps[2].steps = 80;
  eps[2].final_position_error_m = 0.4;
  return eps;
}

TEST(MetricsReport, JsonReadsBackTheRatesAndPerEpisodeValues) {
  const auto eps = three_episodes();
  const EvalMetrics m = compute_metrics(eps, 1, 200);
  MetricsContext c;
  c.run = "runs/x";
  c.scenario_file = "scenarios/default.yaml";
  c.seed = 1000;
  c.control = "full";
  c.training_steps = 20480;
  c.training_wall_s = 90.0;
  const auto file = test::temp_dir("metrics_report") / "metrics.json";
  write_text_file_atomic(file.string(), metrics_to_json(m, eps, c));
  const MetricsFile f = load_metrics_file(file.string());
  EXPECT_EQ(f.run, "runs/x");
  EXPECT_NEAR(f.success_rate, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(f.collision_rate, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(f.final_distance_m, 3.6 / 3.0, 1e-12);
  EXPECT_NEAR(f.steps_per_episode, 50.0, 1e-12);
  EXPECT_EQ(f.training_steps, 20480);
  EXPECT_EQ(f.returns, (std::vector<double>{10.0, -4.0, 7.0}));
  EXPECT_EQ(f.successes, (std::vector<double>{1.0, 0.0, 1.0}));
  const std::string md = metrics_to_markdown(m, c);
  EXPECT_NE(md.find("3 held-out episodes (seed 1000)"), std::string::npos) << md;
  EXPECT_NE(md.find("| success | 66.7 %"), std::string::npos) << md;
  EXPECT_NE(md.find("parked (the strict criterion)"), std::string::npos) << md;
}

TEST(MetricsReport, CollisionsWithMovingTrafficAreARowOnlyWhereThereWasTraffic) {
  auto eps = three_episodes();
  MetricsContext c;
  c.run = "runs/x";
  c.control = "full";
  const std::string row = "| collision with moving traffic |";
  EXPECT_EQ(metrics_to_markdown(compute_metrics(eps, 1, 200), c).find(row), std::string::npos);
  EXPECT_EQ(metrics_to_json(compute_metrics(eps, 1, 200), eps, c).find("moving_collision_rate"), std::string::npos);
  for (EpisodeSummary& e : eps) e.with_traffic = true;
  eps[1].collision_moving = true;
  const EvalMetrics m = compute_metrics(eps, 1, 200);
  EXPECT_NEAR(m.moving_collision_rate.value, 1.0 / 3.0, 1e-12);
  EXPECT_NE(metrics_to_markdown(m, c).find(row + " 33.3 %"), std::string::npos) << metrics_to_markdown(m, c);
  EXPECT_NE(metrics_to_json(m, eps, c).find("\"moving_collision_rate\": 0.333"), std::string::npos);
}

TEST(MetricsReport, WrongFilesAreBadInputNamingThem) {
  const auto dir = test::temp_dir("metrics_report_bad");
  const std::string other = (dir / "other.json").string();
  write_text_file_atomic(other, "{\"format\": \"something else\"}");
  EXPECT_NE(test::message_of([&] { load_metrics_file(other); }).find(other), std::string::npos);
  EXPECT_EQ(test::message_of([&] { load_metrics_file(other); }), other + ":1: metrics: /format: not a parkrl.metrics.v1 file");
  const std::string typed = (dir / "typed.json").string();
  write_text_file_atomic(typed, "{\"format\": \"parkrl.metrics.v1\", \"run\": 3}");
  EXPECT_NE(test::message_of([&] { load_metrics_file(typed); }).find(typed), std::string::npos);
}

}  // namespace
}  // namespace parkrl
