// The route planner's rules (plan/route_planner.h) on a parallel street:
// a car pushed off its route is stopped, then planned for from where it
// stands, within the replan budget and no further; a replan that finds
// nothing leaves a stop with the wheels centred; the fallback search
// finds what the first cannot; a shot replaces the route only when clear;
// a detour is driven to its end and the route planned again from there; a
// replan on another scenario keeps the old route where it finds none.
#include "plan/route_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/plan_scenes.h"

namespace parkrl {
namespace {

using test::kCar;

RoutePlannerConfig by_expansions(int max_replans) {
  RoutePlannerConfig c;
  c.planner = test::by_expansions();
  c.max_replans = max_replans;
  return c;
}

TEST(RoutePlanner, StopsOffTheRouteThenReplansFromWhereTheCarStandsWithinItsBudget) {
  const Scenario sc = test::parallel_street(8.0);
  RoutePlanner route(kCar, by_expansions(1));
  route.begin(sc);
  ASSERT_TRUE(route.plan(sc.start)) << route.last_plan().why_not;
  EXPECT_FALSE(route.command(sc.start, 0.0, 0.0, 0.1).off_track);

  const Pose2 pushed{sc.start.x_m, sc.start.y_m + 1.0, sc.start.heading_rad};  // 1 m left of the route
  const TrackerCommand moving = route.command(pushed, 1.5, 0.0, 0.1);
  EXPECT_TRUE(moving.off_track);
  EXPECT_TRUE(route.stopping_to_replan());
  EXPECT_EQ(moving.speed_m_s, 0.0);
  EXPECT_EQ(route.replans(), 0);

  const TrackerCommand standing = route.command(pushed, 0.0, 0.0, 0.1);
  EXPECT_EQ(route.replans(), 1);
  ASSERT_TRUE(route.has_route());
  EXPECT_FALSE(standing.off_track);
  EXPECT_FALSE(route.stopping_to_replan());
  const Pose2& first = route.last_plan().path.poses.front().pose;
  EXPECT_NEAR(first.x_m, pushed.x_m, 1e-9);  // the new route starts where the car stands
  EXPECT_NEAR(first.y_m, pushed.y_m, 1e-9);

  // The budget spent: the car tracks the route it has, without a stop.
  const Pose2 again{pushed.x_m, pushed.y_m + 1.0, pushed.heading_rad};
  const TrackerCommand beyond = route.command(again, 0.0, 0.0, 0.1);
  EXPECT_TRUE(beyond.off_track);
  EXPECT_FALSE(route.stopping_to_replan());
  EXPECT_EQ(route.replans(), 1);

  route.begin(sc);  // a new episode: no route, a fresh budget
  EXPECT_FALSE(route.has_route());
  EXPECT_EQ(route.replans(), 0);
  EXPECT_EQ(route.planning_time_s(), 0.0);
}

TEST(RoutePlanner, AReplanThatFindsNothingLeavesAStopWithTheWheelsCentred) {
  const Scenario sc = test::parallel_street(8.0);
  RoutePlanner route(kCar, by_expansions(3));
  route.begin(sc);
  ASSERT_TRUE(route.plan(sc.start));
  const OrientedBox& rear_car = sc.statics[2].box;  // no path starts inside a parked car
  const Pose2 in_a_car{rear_car.centre_m.x(), rear_car.centre_m.y(), rear_car.heading_rad};
  for (int i = 0; i < 3; ++i) {
    const TrackerCommand cmd = route.command(in_a_car, 0.0, 0.3, 0.1);
    EXPECT_EQ(cmd.steer_rad, 0.0);
    EXPECT_EQ(cmd.speed_m_s, 0.0);
  }
  EXPECT_FALSE(route.has_route());
  EXPECT_EQ(route.replans(), 1);  // the standing car does not search again
}

TEST(RoutePlanner, TheFallbackFindsTheRouteTheFirstSearchCannot) {
  const Scenario sc = test::parallel_street(8.0);
  RoutePlannerConfig alone = by_expansions(3);
  alone.planner = test::blocked_in_the_slot();
  RoutePlanner first_only(kCar, alone);
  first_only.begin(sc);
  EXPECT_FALSE(first_only.plan(sc.start));
  EXPECT_EQ(first_only.command(sc.start, 0.0, 0.0, 0.1).speed_m_s, 0.0);

  RoutePlannerConfig with_fallback = alone;
  with_fallback.fallback = test::by_expansions();
  RoutePlanner route(kCar, with_fallback);
  route.begin(sc);
  EXPECT_TRUE(route.plan(sc.start)) << route.last_plan().why_not;
}

TEST(RoutePlanner, AShotReplacesTheRouteOnlyWhenItIsClear) {
  const Scenario sc = test::parallel_street(8.0);
  RoutePlanner route(kCar, by_expansions(0));
  route.begin(sc);
  ASSERT_TRUE(route.plan(sc.start));
  const double length_m = route.last_plan().path.length_m;
  const OrientedBox& rear_car = sc.statics[2].box;
  EXPECT_FALSE(route.shoot({rear_car.centre_m.x(), rear_car.centre_m.y(), 0.0}));  // from inside a parked car
  EXPECT_TRUE(route.has_route());
  EXPECT_DOUBLE_EQ(route.last_plan().path.length_m, length_m);

  // From a pose near the end of the planned route a shot is clear.
  const std::vector<GearPose>& poses = route.last_plan().path.poses;
  const Pose2 near_end = poses[poses.size() * 9 / 10].pose;
  ASSERT_TRUE(route.shoot(near_end));
  EXPECT_LT(route.last_plan().path.length_m, length_m);
  EXPECT_NEAR(route.last_plan().path.poses.front().pose.x_m, near_end.x_m, 1e-9);
}

TEST(RoutePlanner, ADetourIsDrivenToItsEndThenTheRouteIsPlannedFromThere) {
  const Scenario sc = test::parallel_street(8.0);
  RoutePlanner route(kCar, by_expansions(0));  // no off-route replans: the detour's does not count
  route.begin(sc);
  ASSERT_TRUE(route.plan(sc.start));
  // One metre straight back from the start (body centre, reverse gear).
  std::vector<GearPose> back;
  for (int i = 0; i <= 20; ++i) {
    const double d = -0.05 * i;
    back.push_back({{sc.start.x_m + d * std::cos(sc.start.heading_rad), sc.start.y_m + d * std::sin(sc.start.heading_rad),
                     sc.start.heading_rad},
                    -1});
  }
  route.detour(back);
  const TrackerCommand along = route.command(sc.start, 0.0, 0.0, 0.1);
  EXPECT_LT(along.speed_m_s, 0.0) << "backwards, along the detour";
  // At its end, still rolling: a stop, and no route yet.
  const Pose2 end = back.back().pose;
  EXPECT_EQ(route.command(end, -0.5, 0.0, 0.1).speed_m_s, 0.0);
  EXPECT_NEAR(route.last_plan().path.poses.front().pose.x_m, sc.start.x_m, 1e-9);
  // Standing there: a route from where it ends.
  route.command(end, 0.0, 0.0, 0.1);
  ASSERT_TRUE(route.has_route());
  EXPECT_EQ(route.replans(), 0);
  const Pose2& first = route.last_plan().path.poses.front().pose;
  EXPECT_NEAR(first.x_m, end.x_m, 1e-9);
  EXPECT_NEAR(first.y_m, end.y_m, 1e-9);
}

TEST(RoutePlanner, AReplanOnAnotherScenarioKeepsTheRouteWhereItFindsNone) {
  const Scenario sc = test::parallel_street(8.0);
  RoutePlanner route(kCar, by_expansions(3));
  route.begin(sc);
  ASSERT_TRUE(route.plan(sc.start));
  const double length_m = route.last_plan().path.length_m;
  // A car standing in the target slot: no way in.
  Scenario blocked = sc;
  blocked.statics.push_back({"standing:in_the_slot", StaticKind::kParkedCar, sc.target.box});
  EXPECT_FALSE(route.replan_on(blocked, sc.start));
  ASSERT_TRUE(route.has_route());
  EXPECT_DOUBLE_EQ(route.last_plan().path.length_m, length_m);
  EXPECT_GT(route.planning_time_s(), 0.0);
  // The planner is back on its scenario: the same search finds the same route.
  ASSERT_TRUE(route.plan(sc.start));
  EXPECT_DOUBLE_EQ(route.last_plan().path.length_m, length_m);
  // Around a car standing clear of the way, a route on the new scenario.
  Scenario beside = sc;
  beside.statics.push_back({"standing:far", StaticKind::kParkedCar, {{sc.start.x_m - 20.0, sc.start.y_m}, 0.0, 4.5, 1.8}});
  EXPECT_TRUE(route.replan_on(beside, sc.start));
  EXPECT_EQ(route.replans(), 0);
}

}  // namespace
}  // namespace parkrl
