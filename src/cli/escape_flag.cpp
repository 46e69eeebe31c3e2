#include "cli/escape_flag.h"

#include <vector>

#include "cli/key_value_flag.h"

namespace parkrl {

namespace {

using EscapeKey = SettingKey<StallEscapeConfig>;

const std::vector<EscapeKey>& escape_keys() {
  static const std::vector<EscapeKey> keys = {
      {{"window_steps", 1, 10000, true}, [](StallEscapeConfig& c, double v) { c.window_steps = static_cast<int>(v); }},
      {{"radius_m", 0.0, 10.0}, [](StallEscapeConfig& c, double v) { c.radius_m = v; }},
      {{"escape_steps", 1, 10000, true}, [](StallEscapeConfig& c, double v) { c.escape_steps = static_cast<int>(v); }},
      {{"noise", 0.0, 2.0}, [](StallEscapeConfig& c, double v) { c.noise = v; }},
  };
  return keys;
}

}  // namespace

std::string escape_flag_keys() { return describe_keys(number_keys_of(escape_keys())); }

StallEscapeConfig parse_escape_flag(const std::string& text, StallEscapeConfig base) {
  if (text.empty()) return base;
  base.enabled = true;
  return apply_key_values("--escape", text, escape_keys(), base);
}

}  // namespace parkrl
