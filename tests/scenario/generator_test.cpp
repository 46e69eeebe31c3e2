#include "scenario/generator.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

using test::message_of;

ScenarioSpec spec_of(const std::string& name) { return load_scenario_spec(test::source_path("scenarios/" + name + ".yaml")); }

TEST(Generator, SameSeedSameBytesDifferentSeedsDiffer) {
  const ScenarioGenerator gen(spec_of("bay"));
  EXPECT_EQ(scenario_to_json(gen.generate(11)), scenario_to_json(gen.generate(11)));
  EXPECT_NE(scenario_to_json(gen.generate(11)), scenario_to_json(gen.generate(12)));
  // A second generator from the same spec agrees byte for byte.
  const ScenarioGenerator again(spec_of("bay"));
  EXPECT_EQ(scenario_to_json(gen.generate(5)), scenario_to_json(again.generate(5)));
}

TEST(Generator, FeasibleOverManySeeds) {
  for (const char* name : {"bay", "parallel", "angled", "bay_complex", "parallel_extreme"}) {
    const ScenarioGenerator gen(spec_of(name));
    for (uint64_t seed = 0; seed < 200; ++seed) {
      const Scenario sc = gen.generate(seed);
      ASSERT_FALSE(sc.slots[sc.target.slot].occupied) << name << " " << seed;
      const OrientedBox ego{sc.start.position(), sc.start.heading_rad, sc.vehicle.length_m, sc.vehicle.width_m};
      for (const StaticBox& s : sc.statics) {
        ASSERT_FALSE(overlaps(ego, s.box)) << name << " seed " << seed << " start hits " << s.id;
        OrientedBox inner = sc.target.box;
        inner.length_m -= 0.04;
        inner.width_m -= 0.04;
        ASSERT_FALSE(overlaps(inner, s.box)) << name << " seed " << seed << " target hits " << s.id;
      }
    }
  }
}

TEST(Generator, RarlapSceneIsThePapers) {
  const ScenarioGenerator gen(spec_of("rarlap"));
  const Scenario a = gen.generate(1);
  const Scenario b = gen.generate(2);
  EXPECT_EQ(scenario_to_json(a).substr(scenario_to_json(a).find("\"bounds\"")),
            scenario_to_json(b).substr(scenario_to_json(b).find("\"bounds\"")));  // fixed scene
  // docs/rarlap/paper.md: target (-1.5, -7.21), start (16.67, 3.16) heading 180 deg,
  // milestone (5.34, 2.79) 1 x 1 m, six parked cars 1.8 x 4.5 m.
  EXPECT_NEAR(a.target.box.centre_m.x(), -1.5, 1e-9);
  EXPECT_NEAR(a.target.box.centre_m.y(), -7.21, 1e-9);
  EXPECT_NEAR(a.start.x_m, 16.67, 1e-9);
  EXPECT_NEAR(a.start.y_m, 3.16, 1e-9);
  EXPECT_NEAR(std::abs(a.start.heading_rad), kPi, 1e-9);
  EXPECT_NEAR(a.milestone_m.x(), 5.34, 1e-9);
  EXPECT_NEAR(a.milestone_radius_m, 0.5, 1e-12);
  int cars = 0;
  for (const StaticBox& s : a.statics) {
    if (s.kind != StaticKind::kParkedCar) continue;
    ++cars;
    EXPECT_NEAR(s.box.length_m, 4.5, 1e-12);
    EXPECT_NEAR(s.box.width_m, 1.8, 1e-12);
    EXPECT_NEAR(s.box.heading_rad, kPi / 2, 1e-9);  // nose along +Y
  }
  EXPECT_EQ(cars, 6);
  ASSERT_EQ(a.target.goal_headings_rad.size(), 1u);
  EXPECT_NEAR(a.target.goal_headings_rad[0], -kPi / 2, 1e-9);  // forward into the slot
}

TEST(Generator, SlotStartsFaceTheTargetFromItsAxis) {
  ScenarioSpec spec = spec_of("bay_front");
  spec.start.heading_noise_deg = 0.0;
  spec.start.lateral_m = {0.0, 0.0};
  const ScenarioGenerator gen(spec);
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const Scenario sc = gen.generate(seed);
    const Vec2 into = heading_dir(sc.target.goal_headings_rad[0]);
    const Vec2 offset = sc.target.aisle_end_m - sc.start.position();
    // On the axis (1e-9 m), 3-4.5 m out, facing in (1e-9 rad).
    EXPECT_NEAR(offset.x() * into.y() - offset.y() * into.x(), 0.0, 1e-9);
    EXPECT_GE(offset.dot(into), 3.0 - 1e-9);
    EXPECT_LE(offset.dot(into), 4.5 + 1e-9);
    EXPECT_NEAR(std::abs(wrap_angle_rad(sc.start.heading_rad - sc.target.goal_headings_rad[0])), 0.0, 1e-9);
  }
  spec.direction = ParkingDirection::kReverse;  // backing in: the car faces away from the slot
  const Scenario back = ScenarioGenerator(spec).generate(3);
  EXPECT_NEAR(std::abs(wrap_angle_rad(back.start.heading_rad - back.target.goal_headings_rad[0])), 0.0, 1e-9);
  EXPECT_LT(heading_dir(back.start.heading_rad).dot(back.target.aisle_end_m - back.start.position()), 0.0);
}

// The statics of `kind` dropped from the lot by setting `key` (lot.walls or
// lot.curbs) false, and nothing else: the other statics, the bounds, the
// target and the start as with them; the key reads back from its YAML.
void expect_only_dropped(const std::string& spec_name, StaticKind kind, bool LotSource::*key, uint64_t seed) {
  ScenarioSpec spec = spec_of(spec_name);
  const Scenario with = ScenarioGenerator(spec).generate(seed);
  spec.lot.*key = false;
  const Scenario without = ScenarioGenerator(spec).generate(seed);
  auto count = [](const Scenario& sc, StaticKind k) {
    return std::count_if(sc.statics.begin(), sc.statics.end(), [&](const StaticBox& s) { return s.kind == k; });
  };
  ASSERT_GT(count(with, kind), 0) << spec_name;
  ASSERT_GT(count(with, StaticKind::kParkedCar), 0) << spec_name;
  EXPECT_EQ(count(without, kind), 0);
  for (StaticKind other : {StaticKind::kWall, StaticKind::kCurb, StaticKind::kParkedCar, StaticKind::kPillar}) {
    if (other != kind) {
      EXPECT_EQ(count(without, other), count(with, other)) << spec_name;
    }
  }
  EXPECT_EQ(without.bounds.min_m, with.bounds.min_m);
  EXPECT_EQ(without.bounds.max_m, with.bounds.max_m);
  EXPECT_EQ(without.target.slot, with.target.slot);
  EXPECT_EQ(without.start.x_m, with.start.x_m);
  const ScenarioSpec read = parse_scenario_spec(scenario_spec_to_yaml(spec), "open.yaml");
  EXPECT_FALSE(read.lot.*key);
}

TEST(Generator, ALotWithoutItsWallsKeepsEverythingElse) {
  expect_only_dropped("bay_complex", StaticKind::kWall, &LotSource::walls, 4);  // walls behind the bays, pillars
}

TEST(Generator, AStreetWithoutItsCurbsKeepsEverythingElse) {
  expect_only_dropped("parallel_normal", StaticKind::kCurb, &LotSource::curbs, 5);  // curbs behind both rows
}

TEST(Generator, SlotVariationKeepsRowsAbutting) {
  ScenarioSpec spec = spec_of("bay");
  spec.slots.width_m = Range{3.0, 3.0};
  const ScenarioGenerator gen(spec);
  const Scenario sc = gen.generate(3);
  for (size_t i = 1; i < 20; ++i) {  // the north row
    EXPECT_NEAR(sc.slots[i].box.width_m, 3.0, 1e-12);
    EXPECT_NEAR((sc.slots[i].box.centre_m - sc.slots[i - 1].box.centre_m).norm(), 3.0, 1e-9);
  }
}

TEST(Generator, ImpossibleSpecsAreClearErrors) {
  ScenarioSpec full = spec_of("bay");
  full.occupancy.count = Range{40, 40};
  // bay.yaml gives 'occupancy' but not its 'count': the error is at the section's line.
  ASSERT_EQ(full.key_lines.count("occupancy.count"), 0u);
  ASSERT_GT(full.line_of("occupancy.count"), 0);
  EXPECT_EQ(full.line_of("occupancy.count"), full.line_of("occupancy"));
  EXPECT_EQ(message_of([&] { ScenarioGenerator g(full); }),
            full.file + ":" + std::to_string(full.line_of("occupancy")) +
                ": key 'occupancy.count': at least 40 parked cars leave no free slot (lot 'bay' has 40 slots)");
  ScenarioSpec bad_target = spec_of("bay");
  bad_target.target = {TargetChoice::kId, "north/99"};
  EXPECT_NE(message_of([&] { ScenarioGenerator g(bad_target); }).find("key 'target.id': no slot 'north/99' in lot 'bay'"),
            std::string::npos);
  ScenarioSpec far = spec_of("bay");
  far.start.distance_m = Range{500, 600};
  far.max_attempts = 5;
  const ScenarioGenerator g(far);
  EXPECT_EQ(message_of([&] { g.generate(1); }),
            far.file + ": no feasible scenario in 5 attempts for seed 1: start distance falls off lane 'aisle_w_0'");
  // Slots a centimetre a side (once an abort inside ODE, when the parked
  // cars were drawn smaller than their slots): no slot can hold the car.
  ScenarioSpec tiny = spec_of("bay");
  tiny.slots.width_m = Range{0.01, 0.01};
  tiny.slots.length_m = Range{0.01, 0.01};
  tiny.max_attempts = 3;
  EXPECT_EQ(message_of([&] { ScenarioGenerator(tiny).generate(1); }),
            tiny.file + ": no feasible scenario in 3 attempts for seed 1: the target slot (0.01 x 0.01 m) is smaller "
                        "than the vehicle (1.90 x 4.60 m)");
}

TEST(Generator, SumoOccupancyGivesBusyLot) {
  const ScenarioGenerator gen(spec_of("bay_sumo"), 3);
  ASSERT_EQ(gen.sumo_snapshots().size(), 16u);
  // 60 arrivals/h x 1800 s mean stay: about 30 of the 40 places taken.
  size_t occupied = gen.sumo_snapshots().back().occupants.size();
  EXPECT_GE(occupied, 15u);
  EXPECT_LE(occupied, 40u);
  const Scenario sc = gen.generate(4);
  EXPECT_FALSE(sc.slots[sc.target.slot].occupied);
  const ScenarioGenerator again(spec_of("bay_sumo"), 3);
  EXPECT_EQ(scenario_to_json(gen.generate(9)), scenario_to_json(again.generate(9)));
}

}  // namespace
}  // namespace parkrl
