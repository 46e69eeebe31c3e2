// `drive --traffic`: the planner's settings against moving traffic, each
// bounded, its switches 0 or 1, named in the error that refuses it.
#include "cli/traffic_flag.h"

#include <gtest/gtest.h>

#include "test_paths.h"

namespace parkrl {
namespace {

std::string error_of(const std::string& text) {
  return test::message_of([&] { parse_traffic_flag(text, PlannerDriverConfig{}); });
}

TEST(TrafficFlagTest, SetsTheNamedSettingsAndKeepsTheRest) {
  const PlannerDriverConfig base = planner_driver_config();
  const PlannerDriverConfig c = parse_traffic_flag("escape=0,standing_horizon_s=10,blocked_replans=2", base);
  EXPECT_FALSE(c.escape_traffic);
  EXPECT_DOUBLE_EQ(c.traffic_yield.standing_horizon_s, 10.0);
  EXPECT_EQ(c.max_blocked_replans, 2);
  EXPECT_TRUE(c.traffic_yield.through_cusps);
  EXPECT_DOUBLE_EQ(c.traffic_yield.horizon_s, base.traffic_yield.horizon_s);
  EXPECT_DOUBLE_EQ(c.tracker.cruise_forward_m_s, base.tracker.cruise_forward_m_s);
  EXPECT_FALSE(parse_traffic_flag("through_cusps=0", base).traffic_yield.through_cusps);
  EXPECT_TRUE(parse_traffic_flag("", base).escape_traffic);
}

TEST(TrafficFlagTest, RefusesUnknownKeysValuesOutOfBoundsAndSwitchesThatAreNotWhole) {
  EXPECT_EQ(error_of("escape=0.5"), "--traffic: escape must be a whole number in [0, 1], found '0.5'");
  EXPECT_EQ(error_of("blocked_replans=11"), "--traffic: blocked_replans must be a whole number in [0, 10], found '11'");
  EXPECT_EQ(error_of("clearance_m=-1"), "--traffic: clearance_m must be a number in [0, 2], found '-1'");
  EXPECT_EQ(error_of("horizon_s"), "--traffic: 'horizon_s' is not KEY=VALUE (keys: " + traffic_flag_keys() + ")");
  EXPECT_EQ(error_of("wait=1"), "--traffic: unknown key 'wait' (keys: " + traffic_flag_keys() + ")");
  EXPECT_NE(traffic_flag_keys().find("escape [0, 1]"), std::string::npos);
}

}  // namespace
}  // namespace parkrl
