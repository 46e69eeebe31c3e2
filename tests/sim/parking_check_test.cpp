#include "sim/parking_check.h"

#include <gtest/gtest.h>

#include "sim/sim_scenes.h"

namespace parkrl {
namespace {

// The test scene's slot: 5 x 2.5 m at (0, -8), heading +y; a 4.6 x 1.9 m car.
OrientedBox car_at(double x, double y, double heading_rad) { return {{x, y}, heading_rad, 4.6, 1.9}; }

TEST(ParkingCheckTest, CentredAlignedAndStoppedIsParked) {
  const ScenarioTarget target = test::empty_scene().target;
  const ParkingCheck c = check_parking(car_at(0.0, -8.0, kPi / 2), 0.0, target, {});
  EXPECT_DOUBLE_EQ(c.inside_fraction, 1.0);
  EXPECT_DOUBLE_EQ(c.position_error_m, 0.0);
  EXPECT_NEAR(c.heading_error_rad, 0.0, 1e-12);
  EXPECT_TRUE(c.trigger_touched);
  EXPECT_TRUE(c.parked);
}

TEST(ParkingCheckTest, EachCriterionAloneCanFail) {
  const ScenarioTarget target = test::empty_scene().target;
  // 0.5 m sideways: 0.2 m of the 1.9 m wide car sticks out of the 2.5 m slot.
  const ParkingCheck side = check_parking(car_at(0.5, -8.0, kPi / 2), 0.0, target, {});
  EXPECT_NEAR(side.inside_fraction, 1.7 / 1.9, 1e-12);
  EXPECT_FALSE(side.parked);
  const ParkingCheck turned = check_parking(car_at(0.0, -8.0, kPi / 2 + deg_to_rad(6.0)), 0.0, target, {});
  EXPECT_NEAR(rad_to_deg(turned.heading_error_rad), 6.0, 1e-9);
  EXPECT_FALSE(turned.parked);
  EXPECT_FALSE(check_parking(car_at(0.0, -8.0, kPi / 2), 0.2, target, {}).parked);  // still moving
  const ParkingCheck reversed = check_parking(car_at(0.0, -8.0, -kPi / 2), 0.0, target, {});
  EXPECT_NEAR(reversed.heading_error_rad, kPi, 1e-12);  // nose-out is wrong for a forward-only target
}

TEST(ParkingCheckTest, EitherDirectionAcceptsBothHeadings) {
  ScenarioTarget target = test::empty_scene().target;
  target.goal_headings_rad = {kPi / 2, -kPi / 2};
  EXPECT_TRUE(check_parking(car_at(0.0, -8.0, -kPi / 2), 0.0, target, {}).parked);
}

TEST(ParkingCheckTest, TheTriggerIsTheSmallSquareAtTheSlotCentre) {
  const ScenarioTarget target = test::empty_scene().target;
  // Nose 0.1 m into the trigger square (its edge at y = -8 + 0.2).
  EXPECT_TRUE(check_parking(car_at(0.0, -8.0 + 0.2 + 2.3 - 0.1, kPi / 2), 0.0, target, {}).trigger_touched);
  EXPECT_FALSE(check_parking(car_at(0.0, -8.0 + 0.2 + 2.3 + 0.1, kPi / 2), 0.0, target, {}).trigger_touched);
}

}  // namespace
}  // namespace parkrl
