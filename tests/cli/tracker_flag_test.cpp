// `drive --tracker`: the planner's tracker settings a sweep tunes, each
// bounded, named in the error that refuses it.
#include "cli/tracker_flag.h"

#include <gtest/gtest.h>

#include "test_paths.h"

namespace parkrl {
namespace {

std::string error_of(const std::string& text) {
  return test::message_of([&] { parse_tracker_flag(text, TrackerConfig{}); });
}

TEST(TrackerFlagTest, SetsTheNamedSettingsAndKeepsTheRest) {
  const TrackerConfig base;
  const TrackerConfig t = parse_tracker_flag("cruise_forward_m_s=2.5,decel_m_s2=1.2,max_steer_wait_s=0", base);
  EXPECT_DOUBLE_EQ(t.cruise_forward_m_s, 2.5);
  EXPECT_DOUBLE_EQ(t.decel_m_s2, 1.2);
  EXPECT_DOUBLE_EQ(t.max_steer_wait_s, 0.0);
  EXPECT_DOUBLE_EQ(t.cruise_reverse_m_s, base.cruise_reverse_m_s);
  EXPECT_DOUBLE_EQ(t.final_approach_m_s, base.final_approach_m_s);
  EXPECT_DOUBLE_EQ(parse_tracker_flag("", base).cruise_forward_m_s, base.cruise_forward_m_s);
}

TEST(TrackerFlagTest, RefusesUnknownKeysMalformedPairsAndValuesBeyondTheCar) {
  const std::string keys =
      "cruise_forward_m_s [0.1, 2.5], cruise_reverse_m_s [0.1, 2.5], final_approach_m_s [0.1, 2.5], decel_m_s2 [0.1, "
      "2.5], tight_m_s [0.1, 2.5], max_steer_wait_s [0, 10], preview_m [0, 2], preview_s [0, 2], steer_room_m [0, 2], "
      "preview_reverse_m [0, 2], preview_reverse_s [0, 2]";
  EXPECT_EQ(error_of("speed=2"), "--tracker: unknown key 'speed' (keys: " + keys + ")");
  EXPECT_EQ(error_of("cruise_forward_m_s"), "--tracker: 'cruise_forward_m_s' is not KEY=VALUE (keys: " + keys + ")");
  EXPECT_EQ(error_of("cruise_forward_m_s=3"), "--tracker: cruise_forward_m_s must be a number in [0.1, 2.5], found '3'");
  EXPECT_EQ(error_of("decel_m_s2=fast"), "--tracker: decel_m_s2 must be a number in [0.1, 2.5], found 'fast'");
  EXPECT_EQ(error_of("decel_m_s2=nan"), "--tracker: decel_m_s2 must be a number in [0.1, 2.5], found 'nan'");
  EXPECT_EQ(error_of("decel_m_s2="), "--tracker: decel_m_s2 must be a number in [0.1, 2.5], found ''");
}

}  // namespace
}  // namespace parkrl
