#include "cli/tracker_flag.h"

#include <vector>

#include "cli/key_value_flag.h"

namespace parkrl {

namespace {

struct TrackerKey {
  NumberKey key;
  double TrackerConfig::*field;
};

// The full mode's speed limit and the mask's braking (env/env_config.h).
const std::vector<TrackerKey>& tracker_keys() {
  static const std::vector<TrackerKey> keys = {
      {{"cruise_forward_m_s", 0.1, 2.5}, &TrackerConfig::cruise_forward_m_s},
      {{"cruise_reverse_m_s", 0.1, 2.5}, &TrackerConfig::cruise_reverse_m_s},
      {{"final_approach_m_s", 0.1, 2.5}, &TrackerConfig::final_approach_m_s},
      {{"decel_m_s2", 0.1, 2.5}, &TrackerConfig::decel_m_s2},
      {{"tight_m_s", 0.1, 2.5}, &TrackerConfig::tight_m_s},
      {{"max_steer_wait_s", 0.0, 10.0}, &TrackerConfig::max_steer_wait_s},
      {{"preview_m", 0.0, 2.0}, &TrackerConfig::preview_m},
      {{"preview_s", 0.0, 2.0}, &TrackerConfig::preview_s},
      {{"steer_room_m", 0.0, 2.0}, &TrackerConfig::steer_room_m},
      {{"preview_reverse_m", 0.0, 2.0}, &TrackerConfig::preview_reverse_m},
      {{"preview_reverse_s", 0.0, 2.0}, &TrackerConfig::preview_reverse_s},
  };
  return keys;
}

}  // namespace

std::string tracker_flag_keys() { return describe_keys(number_keys_of(tracker_keys())); }

TrackerConfig parse_tracker_flag(const std::string& text, TrackerConfig base) {
  parse_key_values("--tracker", text, number_keys_of(tracker_keys()), [&](size_t key, double value) {
    base.*(tracker_keys()[key].field) = value;
  });
  return base;
}

}  // namespace parkrl
