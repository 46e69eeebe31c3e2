// Speed planning against moving traffic: wait where driving on meets a
// vehicle predicted at constant velocity, not where waiting does not help.
#include "plan/traffic_yield.h"

#include <gtest/gtest.h>

namespace parkrl {
namespace {

// The car at the origin heading +x, driving straight on.
OrientedBox car_after(double distance_m) { return {{distance_m, 0.0}, 0.0, 4.6, 1.9}; }

MovingObstacle vehicle(Vec2 centre_m, double heading_rad, Vec2 velocity_m_s) {
  return {{centre_m, heading_rad, 4.5, 1.8}, velocity_m_s};
}

TEST(TrafficYield, WaitsForAVehicleThatWouldCrossItsWay) {
  // Coming from the left 12 m ahead at 3 m/s: the car at 2 m/s reaches the
  // crossing after ~6 s, as the vehicle does.
  const std::vector<MovingObstacle> crossing = {vehicle({12.0, 18.0}, -kPi / 2, {0.0, -3.0})};
  EXPECT_TRUE(must_yield(car_after, 2.0, crossing));
  // Past the horizon (10 s), not yet a conflict.
  const std::vector<MovingObstacle> far = {vehicle({12.0, 60.0}, -kPi / 2, {0.0, -3.0})};
  EXPECT_FALSE(must_yield(car_after, 2.0, far));
  // Moving away, or on a parallel lane with room, never one.
  EXPECT_FALSE(must_yield(car_after, 2.0, {vehicle({12.0, 1.0}, kPi / 2, {0.0, 3.0})}));
  EXPECT_FALSE(must_yield(car_after, 2.0, {vehicle({-10.0, 3.5}, 0.0, {3.0, 0.0})}));
  EXPECT_FALSE(must_yield(car_after, 2.0, {}));
}

TEST(TrafficYield, DoesNotWaitWhereWaitingDoesNotHelp) {
  // From behind in the car's lane: standing still is hit as well, so the
  // advice is to get out of the way.
  const std::vector<MovingObstacle> behind = {vehicle({-10.0, 0.0}, 0.0, {5.0, 0.0})};
  EXPECT_FALSE(must_yield(car_after, 2.0, behind));
  EXPECT_EQ(advise_yield(car_after, 2.0, behind), YieldAdvice::kEvade);
  EXPECT_EQ(advise_yield(car_after, 2.0, {vehicle({12.0, 18.0}, -kPi / 2, {0.0, -3.0})}), YieldAdvice::kWait);
  EXPECT_EQ(advise_yield(car_after, 2.0, {}), YieldAdvice::kDriveOn);
}

TEST(TrafficYield, LooksFurtherAheadForTheCarStandingThanForItsRoute) {
  // Head-on down the car's lane from 45 m at 3 m/s: driving on at 2 m/s
  // meets it after ~8 s, standing after ~13.5 s. Over the route's horizon
  // alone (10 s) standing would look safe and the car would wait in the lane.
  const std::vector<MovingObstacle> head_on = {vehicle({45.0, 0.0}, kPi, {-3.0, 0.0})};
  EXPECT_EQ(advise_yield(car_after, 2.0, head_on), YieldAdvice::kEvade);
  TrafficYieldConfig short_look;
  short_look.standing_horizon_s = 10.0;
  EXPECT_EQ(advise_yield(car_after, 2.0, head_on, short_look), YieldAdvice::kWait);
}

TEST(TrafficYield, TheRouteIsPredictedWithAPauseAtEachCusp) {
  // 2 m, a cusp, then 3 m, at 1 m/s with 2 s at the cusp.
  const std::vector<double> segments = {2.0, 3.0};
  EXPECT_DOUBLE_EQ(route_distance_m(0.0, 1.0, segments, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(route_distance_m(1.0, 1.0, segments, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(route_distance_m(3.0, 1.0, segments, 2.0), 2.0);  // standing at the cusp
  EXPECT_DOUBLE_EQ(route_distance_m(4.0, 1.0, segments, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(route_distance_m(5.5, 1.0, segments, 2.0), 3.5);
  EXPECT_DOUBLE_EQ(route_distance_m(60.0, 1.0, segments, 2.0), 5.0);  // stands at the goal
  EXPECT_DOUBLE_EQ(route_distance_m(5.0, 1.0, {}, 2.0), 0.0);
}

TEST(TrafficYield, TheCarsLeastPredictedSpeedCountsForACarThatStands) {
  // The car stands (speed 0) with a vehicle about to cross 1.3 m ahead: at
  // min_speed_m_s it would reach it.
  const std::vector<MovingObstacle> crossing = {vehicle({4.5, 6.0}, -kPi / 2, {0.0, -3.0})};
  EXPECT_TRUE(must_yield(car_after, 0.0, crossing));
  TrafficYieldConfig slow;
  slow.min_speed_m_s = 0.0;
  EXPECT_FALSE(must_yield(car_after, 0.0, crossing, slow));
}

}  // namespace
}  // namespace parkrl
