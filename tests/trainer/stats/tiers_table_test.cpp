// The tiers table from hand-written outputs: the rows and the compute
// column, the policy with the shot as a row of its own, the paired time to
// park over the episodes both parked (the normal interval of stats/; the
// policy's, not the shot's), a fixed scene reported once without intervals,
// the oracle's share, collisions with moving traffic in a traffic tier's
// collision cell, and a malformed output named by its file.
#include "trainer/stats/tiers_table.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_paths.h"

namespace parkrl {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// A metrics.json with the fields the table reads.
std::string metrics(double success, const std::string& outcomes, const std::string& steps) {
  const std::string s = std::to_string(success);
  return R"({"estimates": {"success_rate": {"value": )" + s + R"(, "ci95": [0.5, 1.0]},
  "collision_rate": {"value": 0.0, "ci95": [0.0, 0.1]}, "timeout_rate": {"value": 0.25, "ci95": [0.0, 0.5]},
  "path_length_m": {"value": 12.34}, "gear_changes": {"value": null}, "steps_per_episode": {"value": 150.4}},
 "per_episode": {"outcome": )" + outcomes + R"(, "steps": )" + steps + "}}";
}

TEST(TiersTable, PairsTheEpisodesBothParkedAndCountsAFixedSceneOnce) {
  const fs::path dir = test::temp_dir("tiers_table");
  write(dir / "bay/planner/metrics.json",
        metrics(0.75, R"(["success", "success", "collision", "success"])", "[100, 120, 30, 110]"));
  write(dir / "bay/planner/planner.json", R"({"planning_time_ms_per_episode": 12.25})");
  write(dir / "bay/policy/metrics.json",
        metrics(0.75, R"(["success", "timeout", "success", "success"])", "[90, 600, 80, 100]"));
  write(dir / "bay/policy_time.json", R"({"wall_ms_per_episode": 40.0})");
  write(dir / "bay/policy_shot/metrics.json",
        metrics(1.0, R"(["success", "success", "success", "success"])", "[95, 100, 85, 99]"));
  write(dir / "bay/policy_shot_time.json", R"({"wall_ms_per_episode": 55.5})");
  write(dir / "bay/planner_free/metrics.json",
        metrics(0.5, R"(["success", "timeout", "timeout", "success"])", "[90, 600, 600, 100]"));
  write(dir / "bay/planner_free_time.json", R"({"wall_ms_per_episode": 20.0})");
  // A traffic tier's collisions say how many were with moving vehicles.
  write(dir / "lane/planner/metrics.json",
        R"({"estimates": {"success_rate": {"value": 0.5, "ci95": [0.0, 1.0]},
  "collision_rate": {"value": 0.5, "ci95": [0.0, 1.0]}, "moving_collision_rate": {"value": 0.25, "ci95": [0.0, 0.5]},
  "timeout_rate": {"value": 0.0, "ci95": [0.0, 0.0]}, "path_length_m": {"value": 10.0}, "gear_changes": {"value": 1.0},
  "steps_per_episode": {"value": 100.0}}, "per_episode": {"outcome": ["success", "collision", "success", "collision"],
  "steps": [100, 50, 120, 60]}})");
  write(dir / "bay/oracle.log", "seed 1: found\nseed 2: no path (walled in)\nother line\n");
  write(dir / "scene/planner/metrics.json", metrics(1.0, R"(["success", "success"])", "[195, 195]"));
  write(dir / "scene/policy/metrics.json", metrics(1.0, R"(["success", "success"])", "[157, 157]"));
  TiersTableOptions o;
  o.dir = dir.string();
  o.tiers = {"bay", "scene", "lane", "absent"};
  o.episodes = 4;
  o.checkpoint = "RUN";
  o.shot = true;
  o.planner_free = "FREE";
  o.planner_free_flags = "--mask-redirect";
  const std::string md = tiers_table_markdown(o);
  EXPECT_NE(md.find("--episodes 4 --seed 1000 --checkpoint RUN --planner-free FREE --planner-free-flags \"--mask-redirect\" --shot`"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| bay | planner_free | 50 (50-100) | 0 (0-10) | 25 (0-50) | 12.3 | - | 150 | 20.0 ms (eval wall) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| bay | planner | 75 (50-100) | 0 (0-10) | 25 (0-50) | 12.3 | - | 150 | 12.2 ms planning |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| bay | policy | 75 (50-100) | 0 (0-10) | 25 (0-50) | 12.3 | - | 150 | 40.0 ms (eval wall) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| bay | policy_shot | 100 (50-100) | 0 (0-10) | 25 (0-50) | 12.3 | - | 150 | 55.5 ms (eval wall) |"),
            std::string::npos)
      << md;
  // Episodes 0 and 3 parked under both: differences -10 and -10.
  EXPECT_NE(md.find("| bay | 2 | 105 | 95 | -10.0 (-10.0 to -10.0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| scene (one scene) | planner | 100 | 0 | 25 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| scene (one scene) | 1 | 195 | 157 | -38.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bay | 2 | 1 | 50.0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| lane | planner | 50 (0-100) | 50 (0-100), 25 moving | 0 (0-0) | 10.0 | 1.0 | 100 | - |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("absent"), std::string::npos);
  write(dir / "bay/guide/metrics.json", R"({"estimates": {}})");
  EXPECT_EQ(test::message_of([&] { tiers_table_markdown(o); }).rfind((dir / "bay/guide/metrics.json").string() + ": a field", 0),
            0u);
}

}  // namespace
}  // namespace parkrl
