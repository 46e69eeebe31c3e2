#include "scenario/spec_yaml.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace parkrl {
namespace {

std::string message_of(const std::string& yaml) {
  try {
    parse_scenario_spec(yaml, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SpecYaml, ReadsFieldsAndResolvesLotPath) {
  const ScenarioSpec s = parse_scenario_spec(R"(
name: t
lot: {dir: ../sumo_net/bay}
slots: {width_m: [2.4, 2.8]}
occupancy: {source: random, count: [3, 5]}
start: {mode: fixed, pose: [1, 2, 90]}
target: {choose: nearest}
direction: either
)", "scenarios/t.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.lot.dir, "sumo_net/bay");
  ASSERT_TRUE(s.slots.width_m.has_value());
  EXPECT_EQ(*s.slots.width_m, (Range{2.4, 2.8}));
  EXPECT_EQ(*s.occupancy.count, (Range{3, 5}));
  EXPECT_NEAR(s.start.pose.heading_rad, kPi / 2, 1e-12);
  EXPECT_EQ(s.direction, ParkingDirection::kEither);
}

TEST(SpecYaml, UnknownKeyNamesFileLineAndKey) {
  EXPECT_EQ(message_of("lot: {dir: x}\noccupancy:\n  source: random\n  probabilty: 0.4\n"),
            "s.yaml:4: key 'occupancy.probabilty': is not a known key");
}

TEST(SpecYaml, DuplicateKeyNamesBothLines) {
  EXPECT_EQ(message_of("lot: {dir: x}\nname: a\ndirection: forward\nname: b\n"),
            "s.yaml:4: key 'name': given twice, first on line 2");
  EXPECT_EQ(message_of("lot: {dir: x}\nstart:\n  mode: lane\n  mode: fixed\n"),
            "s.yaml:4: key 'start.mode': given twice, first on line 3");
}

TEST(SpecYaml, FeasibilityKeys) {
  const ScenarioSpec s = parse_scenario_spec("lot: {dir: x}\nfeasibility: {require_path: true, margin_m: 0.05, max_expansions: 500}\n", "s.yaml");
  EXPECT_TRUE(s.feasibility.require_path);
  EXPECT_DOUBLE_EQ(s.feasibility.margin_m, 0.05);
  EXPECT_EQ(s.feasibility.max_expansions, 500);
  EXPECT_EQ(message_of("lot: {dir: x}\nfeasibility: {max_expansions: 0}\n"),
            "s.yaml:2: key 'feasibility.max_expansions': must be in [1, 10000000] (docs/input_limits.md), found 0");
}

// One number must not ask for unbounded work or nonsense sizes.
TEST(SpecYaml, BoundsNameKeyLineAndBound) {
  EXPECT_EQ(message_of("lot: {dir: x}\nobstacles: {count: 1e9}\n"),
            "s.yaml:2: key 'obstacles.count': must be in [0, 1000] (docs/input_limits.md), found 1000000000");
  EXPECT_EQ(message_of("lot: {dir: x}\nslots:\n  length_m: 1e9\n"),
            "s.yaml:3: key 'slots.length_m': must be in [0, 25] (docs/input_limits.md), found 1000000000");
  EXPECT_EQ(message_of("lot: {dir: x}\nstart: {mode: fixed, pose: [1e300, 0, 0]}\n"),
            "s.yaml:2: key 'start.pose': must be in [-100000, 100000] (docs/input_limits.md), found 1e+300");
  EXPECT_EQ(message_of("lot: {dir: x}\nparked_cars: {length_m: 4, width_m: 40}\n"),
            "s.yaml:2: key 'parked_cars.width_m': must be in [0, 4] (docs/input_limits.md), found 40");
  // Each within its bound, attempts and the oracle's expansions multiply.
  EXPECT_EQ(message_of("lot: {dir: x}\nmax_attempts: 100000\nfeasibility: {require_path: true, max_expansions: 10000}\n"),
            "s.yaml:3: key 'feasibility': max_attempts x max_expansions must be at most 100000000 "
            "(docs/input_limits.md), found 1000000000");
  EXPECT_NO_THROW(parse_scenario_spec("lot: {dir: x}\nmax_attempts: 100000\nfeasibility: {max_expansions: 10000}\n", "s.yaml"));
  // A fixed milestone without its point would sit at the origin.
  EXPECT_EQ(message_of("lot: {dir: x}\nmilestone: {mode: fixed}\n"),
            "s.yaml:2: key 'milestone.mode': fixed needs a point: [x_m, y_m]");
}

TEST(SpecYaml, HugeAndNonFiniteNumbersAreBadInput) {
  EXPECT_EQ(message_of("lot: {dir: x}\nmax_attempts: " + std::string(400, '9') + "\n"),
            "s.yaml:2: key 'max_attempts': must be a number, found '" + std::string(400, '9') + "'");
  EXPECT_EQ(message_of("lot: {dir: x}\nmax_attempts: 1e12\n"),
            "s.yaml:2: key 'max_attempts': must be an integer of at most 10 digits, found '1e12'");
  EXPECT_EQ(message_of("lot: {dir: x}\nmilestone: {radius_m: .nan}\n"),
            "s.yaml:2: key 'milestone.radius_m': must be a finite number, found '.nan'");
}

TEST(SpecYaml, WrongTypeNamesValue) {
  EXPECT_EQ(message_of("lot: {dir: x}\nobstacles:\n  count: many\n"),
            "s.yaml:3: key 'obstacles.count': must be a number, found 'many'");
  EXPECT_EQ(message_of("lot: {dir: x}\ndirection: sideways\n"),
            "s.yaml:2: key 'direction': must be one of forward, reverse, either, found 'sideways'");
  // A list element that is not a number is named (yaml-cpp's "bad conversion" before).
  EXPECT_EQ(message_of("lot: {dir: x}\nstart: {mode: fixed, pose: [1, abc, 0]}\n"),
            "s.yaml:2: key 'start.pose': must be a number, found 'abc'");
  EXPECT_EQ(message_of("lot: {dir: x}\nmilestone: {point: [1, [2]]}\n"),
            "s.yaml:2: key 'milestone.point': must be a number, found 'a list'");
  EXPECT_EQ(message_of("lot: {dir: x}\nstart: {mode: fixed, pose: [1, 2]}\n"),
            "s.yaml:2: key 'start.pose': must be [x_m, y_m, heading_deg]");
}

TEST(SpecYaml, MissingLotAndBadRange) {
  EXPECT_EQ(message_of("name: x\n"), "s.yaml:1: key 'lot': needs 'dir' or both 'net_file' and 'additional_file'");
  EXPECT_EQ(message_of("lot: {dir: x}\nslots: {width_m: [3, 2]}\n"), "s.yaml:2: key 'slots.width_m': range [lo, hi] needs lo <= hi");
  EXPECT_EQ(message_of("lot: {dir: x}\nname: [\n"), "s.yaml:3: malformed YAML: end of sequence flow not found");
}

TEST(SpecYaml, MissingDependentKeyNamesItsMapping) {
  EXPECT_EQ(message_of("lot: {dir: x}\noccupancy:\n  source: pattern\n"),
            "s.yaml:3: key 'occupancy.pattern': is needed when source is pattern");
}

TEST(SpecYaml, RoundTrip) {
  ScenarioSpec s = parse_scenario_spec(R"(
lot: {dir: /lots/bay}
slots: {length_m: 5.5, aisle_offset_m: [-0.5, 0.25]}
occupancy:
  source: sumo
  demand: {arrival_rate_per_h: 90, vehicle_types: [{id: a, length_m: 4, width_m: 1.8, probability: 2}]}
obstacles: {count: [1, 3]}
start: {mode: fixed, pose: [3.5, -2, 45], heading_noise_deg: 4}
milestone: {mode: fixed, point: [1, 2], radius_m: 0.5}
vehicle: rarlap
)", "s.yaml");
  const ScenarioSpec back = parse_scenario_spec(scenario_spec_to_yaml(s), "s.yaml");
  EXPECT_EQ(scenario_spec_to_yaml(back), scenario_spec_to_yaml(s));
  EXPECT_EQ(back.lot.dir, "/lots/bay");
  EXPECT_EQ(*back.slots.length_m, (Range{5.5, 5.5}));
  EXPECT_EQ(back.occupancy.source, OccupancySource::kSumo);
  EXPECT_EQ(back.occupancy.demand.vehicle_types.at(0).id, "a");
  EXPECT_NEAR(back.start.pose.heading_rad, s.start.pose.heading_rad, 1e-12);
  EXPECT_EQ(back.milestone.point_m, s.milestone.point_m);
  EXPECT_EQ(back.vehicle, "rarlap");
}

// Keyword overrides (the Python module's): deep-merged over the file; an
// error they bring in names them, and a later check of a key they set
// names no line of the file.
TEST(SpecYaml, OverridesMergeOverTheFileAndNameThemselves) {
  const std::string bay = std::string(PARKRL_SOURCE_DIR) + "/scenarios/bay_normal.yaml";
  const ScenarioSpec s = load_scenario_spec_with(bay, R"({"occupancy": {"probability": 0.25}, "obstacles": {"count": 0}})", "<kw>");
  EXPECT_DOUBLE_EQ(s.occupancy.probability, 0.25);
  EXPECT_EQ(s.occupancy.source, OccupancySource::kRandom);  // the file's, kept by the merge
  EXPECT_EQ(s.obstacles.count, (Range{0, 0}));
  EXPECT_EQ(s.line_of("occupancy.probability"), 0);
  EXPECT_EQ(s.line_of("slots.width_m"), 4);  // the file's line
  EXPECT_EQ(s.file, bay + " with <kw>");
  std::string what;
  try {
    load_scenario_spec_with(bay, R"({"occupancy": {"probabilty": 0.25}})", "<kw>");
  } catch (const InputError& e) {
    what = e.what();
  }
  EXPECT_EQ(what, "<kw>: key 'occupancy.probabilty': is not a known key");
}

}  // namespace
}  // namespace parkrl
