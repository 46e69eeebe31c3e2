#include "scenario/episode_json.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "test_paths.h"

namespace parkrl {
namespace {

Episode two_step_episode() {
  Episode e;
  e.scenario_seed = 18446744073709551615ull;  // the largest seed survives JSON
  e.spec_name = "bay";
  e.outcome = EpisodeOutcome::kCollision;
  e.episode_return = -42.5;
  e.final_position_error_m = 3.25;
  e.final_heading_error_deg = 12.0;
  e.milestone_reached = true;
  e.steps.push_back({0.0, {1.0, 2.0, 0.5}, 0.0, 0.0, 1, {0.0, 0.0}, 0.0, 8.0, 1.0, {8.0, 8.0}, {}});
  e.steps.push_back({0.1, {1.2, 2.0, 0.5}, -1.5, 0.1, -1, {0.25, -0.75}, -0.1, 2.5, 0.75, {2.5, 8.0}, {0.1, 0.05}});
  e.with_traffic = true;
  e.collision_moving = true;
  e.rays.name = "two";
  e.rays.max_range_m = 8.0;
  e.rays.rays = {{0.5, 0.0, 0.0}, {0.0, 0.25, 1.5}};
  return e;
}

TEST(EpisodeJsonTest, RoundTripsEveryField) {
  const Episode e = two_step_episode();
  const Episode back = episode_from_json(episode_to_json(e), "e.json");
  EXPECT_EQ(back.scenario_seed, e.scenario_seed);
  EXPECT_EQ(back.outcome, EpisodeOutcome::kCollision);
  EXPECT_EQ(back.episode_return, -42.5);
  EXPECT_TRUE(back.milestone_reached);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.steps[1].gear, -1);
  EXPECT_EQ(back.steps[1].action, (std::vector<double>{0.25, -0.75}));
  EXPECT_EQ(back.steps[1].pose.x_m, 1.2);
  EXPECT_EQ(back.steps[1].min_range_m, 2.5);
  EXPECT_EQ(back.steps[1].clearance_m, 0.75);
  EXPECT_EQ(back.steps[1].ranges_m, (std::vector<double>{2.5, 8.0}));
  EXPECT_TRUE(back.steps[0].traffic_track_s.empty());
  EXPECT_EQ(back.steps[1].traffic_track_s, (std::vector<double>{0.1, 0.05}));  // reactive traffic's track times
  EXPECT_TRUE(back.with_traffic);
  EXPECT_TRUE(back.collision_moving);
  EXPECT_FALSE(back.with_pedestrians);  // and the file has no pedestrian key
  EXPECT_EQ(episode_to_json(e).find("pedestrian"), std::string::npos);
  EXPECT_EQ(back.rays, e.rays);
  Episode walked = e;
  walked.with_pedestrians = walked.collision_pedestrian = true;
  const Episode walked_back = episode_from_json(episode_to_json(walked), "e.json");
  EXPECT_TRUE(walked_back.with_pedestrians);
  EXPECT_TRUE(walked_back.collision_pedestrian);
}

TEST(EpisodeJsonTest, FilesWithoutRaysAndClearanceStillRead) {
  // The first episode files had neither; they read with empty ranges.
  std::string text = episode_to_json(two_step_episode());
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("rays");
  for (auto& s : j["steps"]) {
    s.erase("ranges");
    s.erase("clearance");
  }
  const Episode back = episode_from_json(j.dump(), "old.json");
  EXPECT_TRUE(back.rays.rays.empty());
  EXPECT_TRUE(back.steps[1].ranges_m.empty());
  EXPECT_EQ(back.steps[1].clearance_m, 0.0);
}

TEST(EpisodeJsonTest, CsvHasAHeaderAndOneRowPerStep) {
  const std::string csv = episode_to_csv(two_step_episode());
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time_s,x_m,y_m,heading_rad,speed_m_s,steer_rad,gear,reward,min_range_m,clearance_m,a0,a1");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find("0.1,1.2,2,0.5,-1.5,0.1,-1,-0.1,2.5,0.75,0.25,-0.75\n"), std::string::npos);
}

TEST(EpisodeJsonTest, BadFilesAreClearErrors) {
  // The line and column where reading stopped: one past the 30 characters.
  EXPECT_EQ(test::message_of([] { episode_from_json("{\"format\": \"parkrl.episode.v1\"", "e.json"); }).substr(0, 35),
            "e.json:1: column 31: malformed JSON");
  // A number beyond a double is bad input too (nlohmann's out_of_range 406).
  EXPECT_EQ(test::message_of([] { episode_from_json("{\"format\": " + std::string(400, '9') + "}", "e.json"); }).substr(0, 58),
            "e.json: bad JSON: [json.exception.out_of_range.406] number");
  Episode empty = two_step_episode();
  empty.steps.clear();
  // Values that parse but are wrong name their line and pointer.
  const std::string no_steps = episode_to_json(empty);
  const auto line_of = [](const std::string& text, const std::string& key) {
    return 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find(key)), '\n');
  };
  EXPECT_EQ(test::message_of([&] { episode_from_json(no_steps, "e.json"); }),
            "e.json:" + std::to_string(line_of(no_steps, "\"steps\"")) + ": episode: /steps: the episode has no steps");
  EXPECT_EQ(test::message_of([] { episode_from_json("{\n\"format\": \"other\"}", "e.json"); }),
            "e.json:2: episode: /format: not a parkrl.episode.v1 file (format 'other')");
  std::string odd_outcome = episode_to_json(two_step_episode());
  odd_outcome.replace(odd_outcome.find("\"collision\""), 11, "\"parked\"");
  EXPECT_EQ(test::message_of([&] { episode_from_json(odd_outcome, "e.json"); }),
            "e.json:" + std::to_string(line_of(odd_outcome, "\"outcome\"")) +
                ": episode: /outcome: unknown episode outcome 'parked'");
}

}  // namespace
}  // namespace parkrl
