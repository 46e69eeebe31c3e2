// Moving traffic in the scenario: the spec's traffic block, the generator's
// traffic stage (bytes for a seed, the start kept safe, no vehicle from
// behind the car in its lane, static specs unchanged) and the scenario JSON.
#include <gtest/gtest.h>

#include <algorithm>

#include "scenario/generator.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

using test::message_of;

ScenarioSpec spec_of(const std::string& name) { return load_scenario_spec(test::source_path("scenarios/" + name + ".yaml")); }

OrientedBox start_box(const Scenario& sc) {
  return {sc.start.position(), sc.start.heading_rad, sc.vehicle.length_m, sc.vehicle.width_m};
}

TEST(TrafficSpec, ReadsTheBlockAndWritesItBack) {
  const ScenarioSpec s = parse_scenario_spec(
      "lot: {dir: x}\ntraffic: {source: sumo, vehicles: [1, 3], departures_s: [2, 9], speed_m_s: [1, 2], "
      "ahead_gap_m: 5, entry_clearance_m: 12, horizon_s: 40, period_s: 0.2}\n",
      "s.yaml");
  EXPECT_EQ(s.traffic.source, TrafficSource::kSumo);
  EXPECT_EQ(s.traffic.vehicles, (Range{1, 3}));
  EXPECT_EQ(s.traffic.departures_s, (Range{2, 9}));
  EXPECT_EQ(s.traffic.entry_clearance_m, 12.0);
  EXPECT_EQ(s.traffic.period_s, 0.2);
  const ScenarioSpec back = parse_scenario_spec(scenario_spec_to_yaml(s), "s.yaml");
  EXPECT_EQ(back.traffic.vehicles, s.traffic.vehicles);
  EXPECT_EQ(back.traffic.horizon_s, 40.0);
  EXPECT_EQ(back.traffic.ahead_gap_m, 5.0);
  // Without a traffic block nothing of it is written (static specs keep their bytes).
  EXPECT_EQ(scenario_spec_to_yaml(parse_scenario_spec("lot: {dir: x}\n", "s.yaml")).find("traffic"), std::string::npos);
}

TEST(TrafficSpec, BadValuesNameTheirKeyAndLine) {
  auto error_of = [](const std::string& yaml) { return message_of([&] { parse_scenario_spec(yaml, "s.yaml"); }); };
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic: {source: carla}\n").rfind("s.yaml:2: key 'traffic.source'", 0), 0u)
      << error_of("lot: {dir: x}\ntraffic: {source: carla}\n");
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic:\n  vehicles: [1, 51]\n").rfind("s.yaml:3: key 'traffic.vehicles'", 0), 0u);
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic:\n  period_s: 0.001\n").rfind("s.yaml:3: key 'traffic.period_s'", 0), 0u);
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic: {speed_m_s: 0}\n").rfind("s.yaml:2: key 'traffic.speed_m_s'", 0), 0u);
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic: {vehicles: 50, horizon_s: 600, period_s: 0.1}\n"),
            "s.yaml:2: key 'traffic.horizon_s': vehicles x horizon_s / period_s must be at most 200000 poses "
            "(docs/input_limits.md), found 300000");
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic: {vehicle: 3}\n"), "s.yaml:2: key 'traffic.vehicle': is not a known key");
}

TEST(TrafficScenario, TheSameSeedGivesTheSameBytes) {
  const ScenarioGenerator gen(spec_of("bay_traffic"));
  const std::string a = scenario_to_json(gen.generate(21));
  EXPECT_EQ(a, scenario_to_json(ScenarioGenerator(spec_of("bay_traffic")).generate(21)));
  EXPECT_NE(a.find("\"traffic\""), std::string::npos);
  EXPECT_NE(a, scenario_to_json(gen.generate(22)));
}

TEST(TrafficScenario, TrafficChangesNothingElseOfTheScenario) {
  ScenarioSpec with = spec_of("bay_traffic");
  ScenarioSpec without = with;
  without.traffic = TrafficSpec{};
  const ScenarioGenerator a(with), b(without);
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Scenario sa = a.generate(seed);
    EXPECT_FALSE(sa.traffic.empty()) << seed;
    sa.traffic = ScenarioTraffic{};
    EXPECT_EQ(scenario_to_json(sa), scenario_to_json(b.generate(seed))) << seed;
  }
}

TEST(TrafficScenario, NoVehicleComesNearTheStartOrFromBehindInTheCarsLane) {
  for (const char* name : {"bay_traffic", "parallel_traffic"}) {
    const ScenarioGenerator gen(spec_of(name));
    int vehicles = 0;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const Scenario sc = gen.generate(seed);
      const OrientedBox start = start_box(sc);
      const Vec2 forward = heading_dir(sc.start.heading_rad);
      for (const TrafficVehicle& v : sc.traffic.vehicles) {
        ++vehicles;
        for (const Pose2& p : v.poses) {
          ASSERT_GE(box_distance_m(start, {p.position(), p.heading_rad, v.length_m, v.width_m}), 0.3)
              << name << " seed " << seed << " " << v.id;
        }
        // Driving the car's way: it starts ahead of the car, never behind it.
        const Pose2& first = v.poses.front();
        if (heading_dir(first.heading_rad).dot(forward) > 0.9) {
          EXPECT_GT((first.position() - sc.start.position()).dot(forward), 0.0) << name << " seed " << seed << " " << v.id;
        }
        EXPECT_EQ(v.poses.size() > 0, true);
      }
    }
    EXPECT_GT(vehicles, 40) << name;  // 4-8 drawn a scenario; some are dropped by the rules
  }
}

TEST(TrafficSpec, ReadsThePedestriansAndWritesThemBackOnlyWhenThereAreAny) {
  const ScenarioSpec s = parse_scenario_spec(
      "lot: {dir: x}\ntraffic: {source: sumo, pedestrians: [1, 4], walking_speed_m_s: [0.9, 1.1], "
      "pedestrian_clearance_m: 3}\n",
      "s.yaml");
  EXPECT_EQ(s.traffic.pedestrians, (Range{1, 4}));
  EXPECT_EQ(s.traffic.walking_speed_m_s, (Range{0.9, 1.1}));
  const ScenarioSpec back = parse_scenario_spec(scenario_spec_to_yaml(s), "s.yaml");
  EXPECT_EQ(back.traffic.pedestrians, s.traffic.pedestrians);
  EXPECT_EQ(back.traffic.pedestrian_clearance_m, 3.0);
  EXPECT_EQ(scenario_spec_to_yaml(spec_of("bay_traffic")).find("pedestrian"), std::string::npos);
  auto error_of = [](const std::string& yaml) { return message_of([&] { parse_scenario_spec(yaml, "s.yaml"); }); };
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic:\n  walking_speed_m_s: [0, 1]\n"),
            "s.yaml:3: key 'traffic.walking_speed_m_s': must be > 0");
  EXPECT_EQ(error_of("lot: {dir: x}\ntraffic:\n  pedestrians: [1, 60]\n").rfind("s.yaml:3: key 'traffic.pedestrians'", 0), 0u);
}

// The lane the car starts in, by its edge: the lane nearest the start.
std::string start_edge(const Scenario& sc) {
  const ScenarioLane* best = nullptr;
  for (const ScenarioLane& lane : sc.lanes) {
    if (!best || polyline_project(lane.shape_m, sc.start.position()).distance_m <
                     polyline_project(best->shape_m, sc.start.position()).distance_m) {
      best = &lane;
    }
  }
  return best ? best->edge_id : std::string();
}

// bay_pedestrians: its people walk the aisle from time 0, never near the
// car's start nor from behind it in its lane, beside SUMO's cars (which
// brake for them); the rest of the scenario is bay_traffic's, seed for seed.
TEST(TrafficScenario, PedestriansWalkFromTheStartClearOfTheCar) {
  const ScenarioGenerator gen(spec_of("bay_pedestrians"));
  const ScenarioGenerator cars(spec_of("bay_traffic"));
  int pedestrians = 0, vehicles = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario sc = gen.generate(seed);
    const OrientedBox start = start_box(sc);
    const Vec2 forward = heading_dir(sc.start.heading_rad);
    const std::string own_edge = start_edge(sc);
    for (const TrafficVehicle& v : sc.traffic.vehicles) {
      if (!v.pedestrian) {
        ++vehicles;
        continue;
      }
      ++pedestrians;
      EXPECT_EQ(v.start_s, 0.0) << seed << " " << v.id;
      EXPECT_GE((v.poses.front().position() - sc.start.position()).norm(), 5.0) << seed << " " << v.id;
      for (const Pose2& p : v.poses) {
        ASSERT_GE(box_distance_m(start, {p.position(), p.heading_rad, v.length_m, v.width_m}), 0.3) << seed << " " << v.id;
      }
      if (v.edge_id == own_edge) {  // ahead of the car, walking on away from it
        EXPECT_GT((v.poses.front().position() - sc.start.position()).dot(forward), 5.0) << seed << " " << v.id;
        EXPECT_GT(heading_dir(v.poses.front().heading_rad).dot(forward), 0.9) << seed << " " << v.id;
      }
    }
    Scenario same = cars.generate(seed);
    sc.traffic = same.traffic = ScenarioTraffic{};
    same.spec_name = sc.spec_name;
    EXPECT_EQ(scenario_to_json(sc), scenario_to_json(same)) << seed;
  }
  EXPECT_GT(pedestrians, 40);  // 2-5 drawn a scenario; some are left out by the rules
  EXPECT_GT(vehicles, 40);
}

TEST(TrafficScenario, JsonRoundTripIsExactAndBoundsThePoses) {
  for (const char* name : {"parallel_traffic", "bay_pedestrians"}) {
    const Scenario sc = ScenarioGenerator(spec_of(name)).generate(3);
    ASSERT_FALSE(sc.traffic.empty());
    const std::string text = scenario_to_json(sc);
    const Scenario back = scenario_from_json(text, "s.json");
    EXPECT_EQ(back.traffic, sc.traffic) << name;
    EXPECT_EQ(scenario_to_json(back), text) << name;
  }
  const Scenario sc = ScenarioGenerator(spec_of("parallel_traffic")).generate(3);
  const std::string text = scenario_to_json(sc);
  std::string bad = text;
  const size_t at = bad.find("\"period_s\"");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, bad.find(',', at) - at, "\"period_s\": 0.001");
  EXPECT_EQ(message_of([&] { scenario_from_json(bad, "s.json"); }),
            "s.json: bad scenario: traffic.period_s 0.001 is outside [0.02, 1]");
}

}  // namespace
}  // namespace parkrl
