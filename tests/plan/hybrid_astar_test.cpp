// Hybrid A*: paths in an empty lot and into a parallel slot 1.3 car lengths
// long, a parallel slot's own stage shares, "no path" quickly for a
// walled-in target, and never a path that collides (1000 generated
// scenarios, every pose re-checked against every static without the
// acceleration structure). The fallback planner returns its first search's
// path when there is one, else its second's, with what both spent.
#include "plan/hybrid_astar.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "plan/fallback_planner.h"
#include "plan/parallel_gap.h"

#include "plan/checked_generator.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "support/plan_scenes.h"
#include "test_paths.h"

namespace parkrl {
namespace {

using test::blocked_in_the_slot;
using test::by_expansions;
using test::kCar;
using test::parallel_street;

// Every pose of the path clear of every static (no margin) and inside the bounds.
void expect_collision_free(const Scenario& sc, const PlanResult& r, const std::string& what) {
  ASSERT_GE(r.path.poses.size(), 2u);
  for (size_t i = 0; i < r.path.poses.size(); ++i) {
    const Pose2& p = r.path.poses[i].pose;
    const OrientedBox car{p.position(), p.heading_rad, kCar.length_m, kCar.width_m};
    for (const Vec2& c : car.corners()) ASSERT_TRUE(sc.bounds.contains(c)) << what << " pose " << i << " leaves the lot";
    for (const StaticBox& s : sc.statics) {
      ASSERT_FALSE(overlaps(car, s.box)) << what << " pose " << i << " hits " << s.id;
    }
    if (i > 0) {
      ASSERT_LT((p.position() - r.path.poses[i - 1].pose.position()).norm(), 0.06) << what << " pose " << i;
    }
  }
}

// The path ends at the goal: the slot centre region, an accepted heading.
void expect_reaches_target(const Scenario& sc, const PlanResult& r) {
  const Pose2& end = r.path.poses.back().pose;
  const OrientedBox car{end.position(), end.heading_rad, kCar.length_m, kCar.width_m};
  EXPECT_GE(intersection_area_m2(car, sc.target.box) / car.area_m2(), 0.95);
  double best = 10.0;
  for (double h : sc.target.goal_headings_rad) best = std::min(best, std::abs(wrap_angle_rad(end.heading_rad - h)));
  EXPECT_LT(best, deg_to_rad(1.0));
}

TEST(HybridAStar, FindsAPathInAnEmptyLot) {
  const ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/bay_easy.yaml"));
  const auto generator = make_generator(spec);
  for (uint64_t seed : {1, 2, 3}) {
    const Scenario sc = generator->generate(seed);
    const PlanResult r = HybridAStar(sc, kCar).plan(sc.start);
    ASSERT_TRUE(r.found) << "seed " << seed << ": " << r.why_not;
    expect_collision_free(sc, r, "bay_easy");
    expect_reaches_target(sc, r);
    EXPECT_GT(r.expansions, 0);
    EXPECT_NEAR(r.path.length_m, path_length_m(r.path.poses), 1e-9);
  }
}

// 1.3 car lengths (5.98 m) with the curb 0.15 m from the car is the limit of
// this car (minimum turning radius 3.93 m, rear overhang 0.93 m): a way in
// exists at full lock without clearance, which is what the feasibility
// oracle plans with. With the default 5 cm slot clearance, 1.35 lengths.
TEST(HybridAStar, ParksBetweenCarsOnePointThreeCarLengthsApart) {
  const Scenario sc = parallel_street(1.3 * kCar.length_m);
  PlannerConfig oracle;
  oracle.margin_m = oracle.slot_margin_m = 0.0;
  oracle.steer_limit_fraction = 1.0;
  oracle.max_time_s = 30.0;
  const PlanResult r = HybridAStar(sc, kCar, oracle).plan(sc.start);
  ASSERT_TRUE(r.found) << r.why_not;
  expect_collision_free(sc, r, "parallel 1.3 L");
  expect_reaches_target(sc, r);
  EXPECT_GE(r.path.cusps, 2) << "a gap of 1.3 car lengths needs back and forth";
}

TEST(HybridAStar, ParksBetweenCarsOnePointThreeFiveCarLengthsApartWithClearance) {
  const Scenario sc = parallel_street(1.35 * kCar.length_m);
  PlannerConfig config;
  config.max_time_s = 30.0;  // the expansion limit decides, not the machine's speed
  const PlanResult r = HybridAStar(sc, kCar, config).plan(sc.start);
  ASSERT_TRUE(r.found) << r.why_not;
  expect_collision_free(sc, r, "parallel 1.35 L");
  expect_reaches_target(sc, r);
  EXPECT_GE(r.path.cusps, 1);
}

TEST(HybridAStar, AParallelSlotSearchesWithItsOwnStageShares) {
  const Scenario street = parallel_street(1.35 * kCar.length_m);
  ASSERT_TRUE(is_parallel_slot(street.target));
  PlannerConfig config = by_expansions();
  const PlanResult shared = HybridAStar(street, kCar, config).plan(street.start);
  ASSERT_TRUE(shared.found) << shared.why_not;
  // No share for any stage: each stops at its first expansion.
  config.stage_shares_parallel = {0.0, 0.0, 0.0};
  const PlanResult none = HybridAStar(street, kCar, config).plan(street.start);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.expansions, 3);
  // The same slot with its aisle end on a short side reads as a bay: the
  // bays' shares apply, and the search is the first one's.
  Scenario bay_like = street;
  bay_like.target.aisle_end_m = street.target.box.centre_m + Vec2(0.5 * street.target.box.length_m, 0.0);
  ASSERT_FALSE(is_parallel_slot(bay_like.target));
  const PlanResult bay = HybridAStar(bay_like, kCar, config).plan(bay_like.start);
  ASSERT_TRUE(bay.found) << bay.why_not;
  EXPECT_EQ(bay.expansions, shared.expansions);
  EXPECT_DOUBLE_EQ(bay.path.length_m, shared.path.length_m);
}

TEST(HybridAStar, AWalledInTargetHasNoPathAndSaysSoQuickly) {
  Scenario sc = parallel_street(8.0);
  const OrientedBox& slot = sc.target.box;
  // Walls on all four sides of the slot, clear of the slot itself.
  sc.statics.push_back({"w n", StaticKind::kWall, {{0.0, slot.centre_m.y() + 1.3}, 0.0, 9.0, 0.2}});
  sc.statics.push_back({"w s", StaticKind::kWall, {{0.0, slot.centre_m.y() - 1.3}, 0.0, 9.0, 0.2}});
  sc.statics.push_back({"w e", StaticKind::kWall, {{4.4, slot.centre_m.y()}, 0.0, 0.2, 2.8}});
  sc.statics.push_back({"w w", StaticKind::kWall, {{-4.4, slot.centre_m.y()}, 0.0, 0.2, 2.8}});
  const PlanResult r = HybridAStar(sc, kCar).plan(sc.start);
  EXPECT_FALSE(r.found);
  // Quickly: the grid heuristic says so before the search expands a node
  // (a count, not a wall-clock time, so that load and sanitizers cannot fail it).
  EXPECT_EQ(r.expansions, 0);
  EXPECT_NE(r.why_not.find("cannot be reached"), std::string::npos) << r.why_not;
}

TEST(HybridAStar, NeverReturnsACollidingPath) {
  PlannerConfig cfg;
  cfg.max_expansions = 1500;  // keeps the test fast; "no path" is fine here
  int found = 0, planned = 0;
  for (const char* tier : {"bay", "bay_complex", "angled", "parallel_normal", "parallel_extreme"}) {
    const auto generator = make_generator(load_scenario_spec(test::source_path(std::string("scenarios/") + tier + ".yaml")));
    for (uint64_t seed = 0; seed < 200; ++seed) {
      const Scenario sc = generator->generate(seed);
      const PlanResult r = HybridAStar(sc, kCar, cfg).plan(sc.start);
      ++planned;
      if (!r.found) continue;
      ++found;
      expect_collision_free(sc, r, std::string(tier) + " seed " + std::to_string(seed));
      expect_reaches_target(sc, r);
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_EQ(planned, 1000);
  EXPECT_GT(found, 700);
}

TEST(FallbackPlanner, FallsBackWhereTheFirstSearchFindsNothing) {
  const Scenario sc = parallel_street(8.0);
  ASSERT_FALSE(HybridAStar(sc, kCar, blocked_in_the_slot()).plan(sc.start).found);
  const PlanResult alone = HybridAStar(sc, kCar, by_expansions()).plan(sc.start);
  ASSERT_TRUE(alone.found) << alone.why_not;
  FallbackPlanner planner(blocked_in_the_slot(), by_expansions());
  planner.begin(sc, kCar);
  const PlanResult r = planner.plan(sc.start);
  ASSERT_TRUE(r.found) << r.why_not;
  const PlanResult blocked = HybridAStar(sc, kCar, blocked_in_the_slot()).plan(sc.start);
  EXPECT_EQ(r.expansions, blocked.expansions + alone.expansions);  // what both searches spent
  EXPECT_DOUBLE_EQ(r.path.length_m, alone.path.length_m);
  EXPECT_NEAR(planner.planning_time_s(), r.time_s, 1e-12);  // both searches' time
  planner.begin(sc, kCar);
  EXPECT_EQ(planner.planning_time_s(), 0.0);
}

TEST(FallbackPlanner, KeepsTheFirstSearchsPath) {
  const Scenario sc = parallel_street(8.0);
  PlannerConfig wide = by_expansions();
  wide.margin_m = 0.2;
  const PlanResult first = HybridAStar(sc, kCar, wide).plan(sc.start);
  ASSERT_TRUE(first.found) << first.why_not;
  FallbackPlanner planner(wide, blocked_in_the_slot());
  planner.begin(sc, kCar);
  const PlanResult r = planner.plan(sc.start);
  EXPECT_EQ(r.expansions, first.expansions);
  EXPECT_DOUBLE_EQ(r.path.length_m, first.path.length_m);
  EXPECT_DOUBLE_EQ(planner.planning_time_s(), r.time_s);  // the fallback never ran
}

TEST(FallbackPlanner, SearchesAloneIntoAParallelGapTighterThanItsMargin) {
  const Scenario sc = parallel_street(8.0);  // 3.4 m longer than the car
  const PlanResult alone = HybridAStar(sc, kCar, by_expansions()).plan(sc.start);
  const PlanResult blocked = HybridAStar(sc, kCar, blocked_in_the_slot()).plan(sc.start);
  ASSERT_TRUE(alone.found) << alone.why_not;
  FallbackPlanner tight(blocked_in_the_slot(), by_expansions(), 3.5);
  tight.begin(sc, kCar);
  const PlanResult r = tight.plan(sc.start);
  EXPECT_EQ(r.expansions, alone.expansions);  // the first search never ran
  EXPECT_DOUBLE_EQ(r.path.length_m, alone.path.length_m);
  FallbackPlanner roomy(blocked_in_the_slot(), by_expansions(), 3.3);
  roomy.begin(sc, kCar);
  EXPECT_EQ(roomy.plan(sc.start).expansions, blocked.expansions + alone.expansions);
}

TEST(ParallelGap, IsTheFreeLengthBetweenTheRowsNeighbours) {
  Scenario sc = parallel_street(8.0);
  EXPECT_NEAR(parallel_gap_m(sc), 8.0, 1e-9);  // the curb beside the row does not count
  // A pillar in the row 1 m ahead of the slot's centre: the gap ends there.
  sc.statics.push_back({"pillar", StaticKind::kPillar, {{1.5, -2.1}, 0.0, 1.0, 0.5}});
  EXPECT_NEAR(parallel_gap_m(sc), 4.0 + 1.0, 1e-9);
  // A bay has none.
  Scenario bay = sc;
  bay.target.aisle_end_m = {0.0, -2.1 + 0.5 * sc.target.box.length_m};  // the aisle end on a short side
  bay.target.box.heading_rad = kPi / 2;
  EXPECT_TRUE(std::isinf(parallel_gap_m(bay)));
}

TEST(FallbackPlanner, PlansOnlyAfterBegin) {
  FallbackPlanner planner(by_expansions(), by_expansions());
  EXPECT_THROW(planner.plan({0.0, 0.0, 0.0}), std::logic_error);
}

}  // namespace
}  // namespace parkrl
