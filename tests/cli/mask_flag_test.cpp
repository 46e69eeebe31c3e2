// `eval --mask`: the action mask's settings for one evaluation, each
// bounded, named in the error that refuses it.
#include "cli/mask_flag.h"

#include <gtest/gtest.h>

#include "test_paths.h"

namespace parkrl {
namespace {

std::string error_of(const std::string& text) {
  return test::message_of([&] { parse_mask_flag(text, ActionMaskConfig{}); });
}

TEST(MaskFlagTest, SetsTheNamedSettingsAndKeepsTheRest) {
  ActionMaskConfig base;
  base.slot_margin_m = 0.03;
  base.redirect = true;
  const ActionMaskConfig c = parse_mask_flag("slot_speed_margin_s=0.04,margin_m=0.2", base);
  EXPECT_DOUBLE_EQ(c.slot_speed_margin_s, 0.04);
  EXPECT_DOUBLE_EQ(c.margin_m, 0.2);
  EXPECT_DOUBLE_EQ(c.slot_margin_m, 0.03);
  EXPECT_TRUE(c.redirect);
  EXPECT_DOUBLE_EQ(c.speed_margin_s, 0.0);
  EXPECT_FALSE(parse_mask_flag("redirect=0", base).redirect);
  EXPECT_DOUBLE_EQ(parse_mask_flag("", base).slot_speed_margin_s, base.slot_speed_margin_s);
  // Settings turn the mask on; none leave it as it was.
  EXPECT_TRUE(c.enabled);
  EXPECT_FALSE(parse_mask_flag("", base).enabled);
}

TEST(MaskFlagTest, RefusesUnknownKeysAndValuesOutOfBounds) {
  EXPECT_EQ(error_of("speed_margin_s=3"), "--mask: speed_margin_s must be a number in [0, 2], found '3'");
  EXPECT_EQ(error_of("redirect=0.5"), "--mask: redirect must be a whole number in [0, 1], found '0.5'");
  EXPECT_EQ(error_of("margin"), "--mask: 'margin' is not KEY=VALUE (keys: " + mask_flag_keys() + ")");
  EXPECT_EQ(error_of("horizon_m=3"), "--mask: unknown key 'horizon_m' (keys: " + mask_flag_keys() + ")");
  EXPECT_NE(mask_flag_keys().find("slot_speed_margin_s [0, 2]"), std::string::npos);
}

}  // namespace
}  // namespace parkrl
