// Traffic that parks and unparks (traffic.parking_manoeuvres): a leaving car
// is its space's parked car until it pulls out, an entering car ends parked
// in a free space, their paths between the lane and the space are clear of
// the statics, of the car's start and of its target, driven at a walking
// pace, and joined to what SUMO drove; the same seed gives the same bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "plan/checked_generator.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

using test::message_of;

ScenarioSpec spec_of(const std::string& name) { return load_scenario_spec(test::source_path("scenarios/" + name + ".yaml")); }

OrientedBox box_at(const Pose2& p, const TrafficVehicle& v) { return {p.position(), p.heading_rad, v.length_m, v.width_m}; }

const ScenarioSlot& slot_named(const Scenario& sc, const std::string& id) {
  return *std::find_if(sc.slots.begin(), sc.slots.end(), [&](const ScenarioSlot& s) { return s.id == id; });
}

size_t index_at(const TrafficVehicle& v, double period_s, double time_s) {
  return static_cast<size_t>(std::lround((time_s - v.start_s) / period_s));
}

TEST(ParkingManoeuvres, SpecKeysReadBackAndBadCountsNameTheirLine) {
  const ScenarioSpec s = parse_scenario_spec(
      "lot: {dir: x}\ntraffic: {source: sumo, parking_manoeuvres: true, leaving: [0, 3], entering: 2}\n", "s.yaml");
  EXPECT_TRUE(s.traffic.parking_manoeuvres);
  EXPECT_EQ(s.traffic.leaving, (Range{0, 3}));
  EXPECT_EQ(s.traffic.entering, (Range{2, 2}));
  const ScenarioSpec back = parse_scenario_spec(scenario_spec_to_yaml(s), "s.yaml");
  EXPECT_TRUE(back.traffic.parking_manoeuvres);
  EXPECT_EQ(back.traffic.leaving, s.traffic.leaving);
  // Off, the keys are not written: the dumps of traffic specs keep their bytes.
  EXPECT_EQ(scenario_spec_to_yaml(parse_scenario_spec("lot: {dir: x}\ntraffic: {source: sumo}\n", "s.yaml"))
                .find("leaving"),
            std::string::npos);
  EXPECT_EQ(message_of([] { parse_scenario_spec("lot: {dir: x}\ntraffic:\n  leaving: [0, 51]\n", "s.yaml"); })
                .rfind("s.yaml:3: key 'traffic.leaving'", 0),
            0u);
}

TEST(ParkingManoeuvres, AGeneratorWithoutThePlannerRefusesTheKey) {
  const std::string message = message_of([] { ScenarioGenerator g(spec_of("bay_manoeuvres")); });
  EXPECT_NE(message.find("bay_manoeuvres.yaml:15: key 'traffic.parking_manoeuvres': needs the planner"),
            std::string::npos)
      << message;
}

TEST(ParkingManoeuvres, LeavingCarsStartParkedAndEnteringCarsEndParked) {
  const ScenarioSpec spec = spec_of("bay_manoeuvres");
  ScenarioSpec off = spec;
  off.traffic.parking_manoeuvres = false;
  const auto gen = make_generator(spec);
  const auto gen_off = make_generator(off);
  std::map<TrafficManoeuvre, int> seen;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const Scenario sc = gen->generate(seed);
    const Scenario plain = gen_off->generate(seed);
    const double period_s = sc.traffic.period_s;
    const OrientedBox start{sc.start.position(), sc.start.heading_rad, sc.vehicle.length_m, sc.vehicle.width_m};
    size_t left = 0;
    for (const TrafficVehicle& v : sc.traffic.vehicles) {
      if (v.manoeuvre == TrafficManoeuvre::kNone) continue;
      ++seen[v.manoeuvre];
      const std::string where = "seed " + std::to_string(seed) + " " + v.id;
      ASSERT_LT(v.manoeuvre_start_s, v.manoeuvre_end_s) << where;
      const size_t a = index_at(v, period_s, v.manoeuvre_start_s), b = index_at(v, period_s, v.manoeuvre_end_s);
      ASSERT_LT(b, v.poses.size()) << where;
      // The path: a walking pace (1 m/s, 0.1 s apart), clear of every static,
      // of the car's start and of its target slot.
      for (size_t k = a; k <= b; ++k) {
        if (k > a) EXPECT_LE((v.poses[k].position() - v.poses[k - 1].position()).norm(), 0.101) << where << " at " << k;
        const OrientedBox here = box_at(v.poses[k], v);
        for (const StaticBox& s : sc.statics) EXPECT_GT(box_distance_m(here, s.box), 0.02) << where << " " << s.id;
        EXPECT_GE(box_distance_m(here, start), 0.3) << where;
        EXPECT_GE(box_distance_m(here, sc.target.box), 0.3) << where;
      }
      const ScenarioSlot& slot = slot_named(sc, v.slot_id);
      if (v.manoeuvre == TrafficManoeuvre::kLeave) {
        // It was the space's parked car: that static is gone, the rest are as without manoeuvres.
        ++left;
        const auto car = std::find_if(plain.statics.begin(), plain.statics.end(),
                                      [&](const StaticBox& s) { return s.id == "car:" + v.slot_id; });
        ASSERT_NE(car, plain.statics.end()) << where;
        EXPECT_EQ(v.start_s, 0.0) << where;
        for (size_t k = 0; k <= a; ++k) {
          EXPECT_EQ(v.poses[k].position(), car->box.centre_m) << where;
          EXPECT_EQ(v.poses[k].heading_rad, car->box.heading_rad) << where;
        }
        EXPECT_EQ(v.length_m, car->box.length_m) << where;
        EXPECT_TRUE(std::none_of(sc.statics.begin(), sc.statics.end(),
                                 [&](const StaticBox& s) { return s.id == car->id; }))
            << where;
        EXPECT_TRUE(slot.occupied) << where;
      } else {
        // It stands in its free slot from the path's end to the recording's.
        EXPECT_FALSE(slot.occupied) << where;
        EXPECT_LT((v.poses.back().position() - slot.box.centre_m).norm(), 0.5) << where;
        for (size_t k = b; k < v.poses.size(); ++k) EXPECT_EQ(v.poses[k], v.poses.back()) << where;
        EXPECT_NEAR(v.start_s + period_s * static_cast<double>(v.poses.size() - 1), spec.traffic.horizon_s, 1e-6)
            << where;
        EXPECT_NE(v.slot_id, sc.slots[static_cast<size_t>(sc.target.slot)].id) << where;
      }
    }
    EXPECT_EQ(sc.statics.size() + left, plain.statics.size()) << "seed " << seed;
  }
  EXPECT_GE(seen[TrafficManoeuvre::kLeave], 6);
  EXPECT_GE(seen[TrafficManoeuvre::kEnter], 3);
}

TEST(ParkingManoeuvres, TheSameSeedGivesTheSameBytesAndTheJsonReadsBack) {
  const std::string a = scenario_to_json(make_generator(spec_of("bay_manoeuvres"))->generate(5));
  EXPECT_EQ(a, scenario_to_json(make_generator(spec_of("bay_manoeuvres"))->generate(5)));
  EXPECT_NE(a.find("\"manoeuvre\""), std::string::npos);
  const Scenario back = scenario_from_json(a, "s.json");
  EXPECT_EQ(scenario_to_json(back), a);
  std::string bad = a;
  const std::string kind = a.find("\"kind\": \"leave\"") != std::string::npos ? "\"kind\": \"leave\"" : "\"kind\": \"enter\"";
  bad.replace(bad.find(kind), kind.size(), "\"kind\": \"park\"");
  EXPECT_NE(message_of([&] { scenario_from_json(bad, "s.json"); }).find("unknown manoeuvre 'park' (leave, enter)"),
            std::string::npos);
}

}  // namespace
}  // namespace parkrl
