#include "cli/mask_flag.h"

#include <vector>

#include "cli/key_value_flag.h"

namespace parkrl {

namespace {

using MaskKey = SettingKey<ActionMaskConfig>;

// Within the run file's bounds (trainer/train_config_yaml.cpp), an open
// lower bound there as a small positive one here.
const std::vector<MaskKey>& mask_keys() {
  static const std::vector<MaskKey> keys = {
      {{"margin_m", 0.0, 2.0}, [](ActionMaskConfig& c, double v) { c.margin_m = v; }},
      {{"slot_margin_m", 0.0, 2.0}, [](ActionMaskConfig& c, double v) { c.slot_margin_m = v; }},
      {{"slot_within_m", 0.0, 50.0}, [](ActionMaskConfig& c, double v) { c.slot_within_m = v; }},
      {{"speed_margin_s", 0.0, 2.0}, [](ActionMaskConfig& c, double v) { c.speed_margin_s = v; }},
      {{"slot_speed_margin_s", 0.0, 2.0}, [](ActionMaskConfig& c, double v) { c.slot_speed_margin_s = v; }},
      {{"brake_m_s2", 0.01, 100.0}, [](ActionMaskConfig& c, double v) { c.brake_m_s2 = v; }},
      {{"min_travel_m", 0.0, 10.0}, [](ActionMaskConfig& c, double v) { c.min_travel_m = v; }},
      {{"redirect_speed_m_s", 0.01, 50.0}, [](ActionMaskConfig& c, double v) { c.redirect_speed_m_s = v; }},
      {{"redirect", 0, 1, true}, [](ActionMaskConfig& c, double v) { c.redirect = v != 0.0; }},
      {{"lot_bounds", 0, 1, true}, [](ActionMaskConfig& c, double v) { c.lot_bounds = v != 0.0; }},
  };
  return keys;
}

}  // namespace

std::string mask_flag_keys() { return describe_keys(number_keys_of(mask_keys())); }

ActionMaskConfig parse_mask_flag(const std::string& text, ActionMaskConfig base) {
  if (text.empty()) return base;
  base.enabled = true;
  return apply_key_values("--mask", text, mask_keys(), base);
}

}  // namespace parkrl
