// Getting out of a moving vehicle's way: the escape is the shortest arc
// that ends where standing is clear of the prediction, it keeps its margin
// to the statics, it starts where a moving car stops, and there is none in
// a box too tight for any arc.
#include "plan/traffic_escape.h"

#include <gtest/gtest.h>

#include "plan/rear_axle.h"

namespace parkrl {
namespace {

const VehicleParams kCar;

Scenario open_lot(double half_width_m) {
  Scenario sc;
  sc.bounds.min_m = Vec2(-30.0, -half_width_m);
  sc.bounds.max_m = Vec2(30.0, half_width_m);
  return sc;
}

OrientedBox car_box(const Pose2& p) { return {p.position(), p.heading_rad, kCar.length_m, kCar.width_m}; }

// From behind in the car's lane at 3 m/s, 30 m back: it reaches the car in ~8.5 s.
const std::vector<MovingObstacle> kFromBehind = {{{{-30.0, 0.0}, 0.0, 4.5, 1.8}, {3.0, 0.0}}};

TEST(TrafficEscape, EndsWhereStandingIsClearOfThePrediction) {
  const Scenario lot = open_lot(10.0);
  const TrafficEscapeConfig config;
  const FootprintChecker statics(lot, kCar.length_m, kCar.width_m, config.statics_margin_m);
  const TrafficYieldConfig yield;
  const Pose2 car{0.0, 0.0, 0.0};
  // Standing where it is, the car is met.
  ASSERT_TRUE(std::isfinite(first_conflict_s([&](double) { return car_box(car); }, kFromBehind,
                                             yield.standing_horizon_s, yield.sample_s, yield.clearance_m)));
  const auto escape = escape_path(car, 0.0, 0.0, kCar, statics, kFromBehind, yield, config);
  ASSERT_TRUE(escape.has_value());
  ASSERT_GE(escape->size(), 2u);
  EXPECT_NEAR(escape->front().pose.x_m, car.x_m, 1e-9);
  EXPECT_NEAR(escape->front().pose.y_m, car.y_m, 1e-9);
  const Pose2 end = escape->back().pose;
  // Out of the lane the vehicle drives: 0.5 m clear of its 1.8 m width.
  const double lateral_m = std::abs(end.y_m);
  EXPECT_GT(lateral_m, 0.5 * 1.8 + 0.5) << "the end stands clear of the vehicle's lane";
  EXPECT_FALSE(std::isfinite(first_conflict_s([&](double) { return car_box(end); }, kFromBehind,
                                              yield.standing_horizon_s, yield.sample_s, yield.clearance_m)));
  for (const GearPose& p : *escape) EXPECT_TRUE(statics.free(p.pose));
  // An arc of the fan, measured on the rear axle (the body centre swings wider).
  double length_m = 0.0;
  for (size_t i = 1; i < escape->size(); ++i) {
    length_m += (rear_axle_pose((*escape)[i].pose, kCar.wheelbase_m).position() -
                 rear_axle_pose((*escape)[i - 1].pose, kCar.wheelbase_m).position())
                    .norm();
  }
  EXPECT_LE(length_m, config.lengths_m.back() + 1e-6);
  EXPECT_GT(length_m, config.lengths_m.front() - 1e-6);
}

TEST(TrafficEscape, StartsWhereAMovingCarStops) {
  const Scenario lot = open_lot(10.0);
  TrafficEscapeConfig config;
  const FootprintChecker statics(lot, kCar.length_m, kCar.width_m, config.statics_margin_m);
  // At 2 m/s straight ahead, braking at 3 m/s^2: it stops 2^2 / 6 = 0.67 m on.
  const auto escape = escape_path({0.0, 0.0, 0.0}, 2.0, 0.0, kCar, statics, kFromBehind, {}, config);
  ASSERT_TRUE(escape.has_value());
  EXPECT_NEAR(escape->front().pose.x_m, 4.0 / 6.0, 0.02);
  EXPECT_NEAR(escape->front().pose.y_m, 0.0, 1e-9);
}

TEST(TrafficEscape, NoneWhereNoArcLeavesTheVehiclesLaneWithItsMarginToTheStatics) {
  // A lane 0.7 m wider than the car, walled: only the straight arcs keep
  // the 0.3 m, and they stay in the way of the vehicle from behind.
  const Scenario lot = open_lot(0.5 * kCar.width_m + 0.35);
  const TrafficEscapeConfig config;
  const FootprintChecker statics(lot, kCar.length_m, kCar.width_m, config.statics_margin_m);
  EXPECT_FALSE(escape_path({0.0, 0.0, 0.0}, 0.0, 0.0, kCar, statics, kFromBehind, {}, config).has_value());
  // With nothing coming, the shortest straight arc would do.
  const auto calm = escape_path({0.0, 0.0, 0.0}, 0.0, 0.0, kCar, statics, {}, {}, config);
  ASSERT_TRUE(calm.has_value());
  EXPECT_NEAR(calm->back().pose.x_m, config.lengths_m.front(), 1e-6);
  EXPECT_NEAR(calm->back().pose.y_m, 0.0, 1e-9);
}

}  // namespace
}  // namespace parkrl
