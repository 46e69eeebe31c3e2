#include "trainer/curriculum.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenario/spec_yaml.h"
#include "test_paths.h"
#include "trainer/train_config.h"

namespace parkrl {
namespace {

const std::string kTwoLessons = R"(name: test
lessons:
  - name: empty
    scenario: bay_easy.yaml
    completion: {measure: success_rate, threshold: 0.8, min_episodes: 20, smoothing: 0.5}
  - name: busy
    scenario: bay.yaml
    set: {occupancy: {probability: 0.9}, start: {distance_m: [10, 11]}}
)";

std::vector<EpisodeEnd> ends(const std::string& level, int n, bool success) {
  return std::vector<EpisodeEnd>(n, EpisodeEnd{0.0, 10, success, !success, level});
}

TEST(CurriculumTest, LessonsReadTheirSpecAndOverrides) {
  const CurriculumSpec c = parse_curriculum(kTwoLessons, test::source_path("scenarios/test_curriculum.yaml"));
  ASSERT_EQ(c.lessons.size(), 2u);
  EXPECT_EQ(c.lessons[0].spec.occupancy.probability, 0.0);
  EXPECT_EQ(c.lessons[1].spec.occupancy.probability, 0.9);
  EXPECT_EQ(c.lessons[1].spec.start.distance_m.lo, 10.0);
  EXPECT_EQ(c.lessons[1].spec.start.lateral_m.lo, -0.3);  // kept from bay.yaml
  EXPECT_EQ(c.lessons[1].spec.name, "busy");
  EXPECT_EQ(c.lessons[0].min_episodes, 20);
}

TEST(CurriculumTest, SequentialLessonsAdvanceOnTheirOwnEpisodesAndLogWhy) {
  Curriculum cur(parse_curriculum(kTwoLessons, test::source_path("scenarios/test_curriculum.yaml")));
  EXPECT_EQ(cur.sample(5).spec_name, "empty");
  EXPECT_EQ(cur.choose(5), 0);  // a scenario made ahead of its reset is checked against this
  EXPECT_EQ(cur.observe(ends("empty", 19, true), 0.1), "");  // fewer than min_episodes
  EXPECT_EQ(cur.observe(ends("other", 50, true), 0.1), "");  // not this lesson's
  EXPECT_EQ(cur.observe(ends("empty", 1, true), 0.1),
            "lesson 'empty' -> 'busy': smoothed success_rate 1 >= 0.8 after 20 episodes");
  EXPECT_EQ(cur.lesson(), 1);
  EXPECT_EQ(cur.sample(5).spec_name, "busy");
  EXPECT_EQ(cur.choose(5), 1);
  EXPECT_EQ(cur.draw(0, 5).spec_name, "empty");  // a level's scenario, whatever the lesson
  EXPECT_EQ(cur.observe(ends("busy", 500, true), 0.5), "");  // the last lesson has no end
  // The state round-trips.
  Curriculum again(parse_curriculum(kTwoLessons, test::source_path("scenarios/test_curriculum.yaml")));
  again.set_state_json(cur.state_json(), "state.json");
  EXPECT_EQ(again.lesson(), 1);
  EXPECT_EQ(again.state_json(), cur.state_json());
}

// The choices are enums read with MapReader::choice; a wrong one
// names the file, line, key and the choices.
TEST(CurriculumTest, ModeAndMeasureAreChoices) {
  const std::string file = test::source_path("scenarios/test_curriculum.yaml");
  std::string yaml = kTwoLessons;
  yaml.replace(yaml.find("name: test"), 10, "name: test\nmode: random");
  EXPECT_EQ(test::message_of([&] { parse_curriculum(yaml, file); }),
            file + ":2: key 'mode': must be one of sequential, sampled, found 'random'");
  yaml = kTwoLessons;
  yaml.replace(yaml.find("measure: success_rate"), 21, "measure: steps");
  EXPECT_EQ(test::message_of([&] { parse_curriculum(yaml, file); }),
            file + ":5: key 'lessons[0].completion.measure': must be one of success_rate, reward, progress, found 'steps'");
  yaml = kTwoLessons;
  yaml.replace(yaml.find("measure: success_rate"), 21, "measure: reward");
  EXPECT_EQ(parse_curriculum(yaml, file).lessons[0].measure, LessonMeasure::kReward);
}

// Every shipped run, its curriculum and every lesson's merged spec read
// within the input bounds (a bound too tight for a shipped curriculum broke
// the main job once), and so does every spec beside them.
TEST(CurriculumTest, EveryShippedRunAndSpecReads) {
  namespace fs = std::filesystem;
  int runs = 0, curricula = 0, specs = 0;
  for (const auto& e : fs::directory_iterator(test::source_path("scenarios/runs"))) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_train_config(e.path().string())) << e.path();
    ++runs;
  }
  for (const auto& e : fs::directory_iterator(test::source_path("scenarios"))) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".yaml") continue;
    if (name.rfind("curriculum", 0) == 0) {
      EXPECT_NO_THROW(load_curriculum(e.path().string())) << e.path();
      ++curricula;
    } else {
      EXPECT_NO_THROW(load_scenario_spec(e.path().string())) << e.path();
      ++specs;
    }
  }
  EXPECT_GE(runs, 8);
  EXPECT_GE(curricula, 3);
  EXPECT_GE(specs, 15);
}

TEST(CurriculumTest, SampledModeFocusesOnTheLevelFurthestBelowItsTarget) {
  std::string yaml = kTwoLessons;
  yaml.replace(yaml.find("name: test"), 10, "name: test\nmode: sampled\nwarmup_episodes: 10\nfocus_share: 1.0");
  Curriculum cur(parse_curriculum(yaml, test::source_path("scenarios/test_curriculum.yaml")));
  cur.observe(ends("empty", 20, true), 0.1);
  cur.observe(ends("busy", 20, false), 0.1);
  EXPECT_EQ(cur.level_success(), (std::vector<double>{1.0, 0.0}));
  for (uint64_t seed = 0; seed < 10; ++seed) EXPECT_EQ(cur.sample(seed).spec_name, "busy");
}

TEST(CurriculumTest, BadCurriculaNameTheKey) {
  const std::string file = test::source_path("scenarios/c.yaml");
  EXPECT_EQ(test::message_of([&] { parse_curriculum("lessons:\n  - name: a\n    scenario: bay.yaml\n    treshold: 1\n", file); }),
            file + ":4: key 'lessons[0].treshold': is not a known key");
  EXPECT_EQ(test::message_of([&] { parse_curriculum("lessons: []\n", file); }), file + ":1: key 'lessons': must be a non-empty list");
  // An override's error is the curriculum file's, at its `set:` line.
  EXPECT_EQ(test::message_of([&] {
              parse_curriculum("lessons:\n  - name: a\n    scenario: bay.yaml\n    set: {ocupancy: 1}\n", file);
            }),
            file + ":4: lesson 'a' set: key 'ocupancy': is not a known key");
  EXPECT_EQ(test::message_of([&] {
              parse_curriculum("lessons:\n  - name: a\n    scenario: bay.yaml\n    set:\n      obstacles: {count: 1e9}\n", file);
            }),
            file + ":5: lesson 'a' set: key 'obstacles.count': must be in [0, 1000] (docs/input_limits.md), found 1000000000");
  EXPECT_EQ(test::message_of([&] { parse_curriculum("lessons:\n  - name: a\n    scenario: bay.yaml\n    set: 3\n", file); }),
            file + ":4: key 'lessons[0].set': must be a mapping of scenario keys to override");
  EXPECT_EQ(test::message_of([&] {
              parse_curriculum("lessons:\n  - name: a\n    scenario: bay.yaml\n    target_success: 1.5\n", file);
            }),
            file + ":4: key 'lessons[0].target_success': must be in [0, 1]");
  EXPECT_EQ(test::message_of([&] { parse_curriculum("warmup_episodes: -4\nlessons:\n  - name: a\n    scenario: bay.yaml\n", file); }),
            file + ":1: key 'warmup_episodes': must be in [0, 1000000000] (docs/input_limits.md), found -4");
  EXPECT_EQ(test::message_of([&] {
              Curriculum c(parse_curriculum(
                  "lessons:\n  - name: a\n    scenario: bay.yaml\n  - name: b\n    scenario: bay.yaml\n    set: {sensor: lidar64}\n",
                  file));
            }),
            file + ": lesson 'b': every lesson needs the same vehicle and sensor as the first ('passenger', 'rarlap')");
}

}  // namespace
}  // namespace parkrl
