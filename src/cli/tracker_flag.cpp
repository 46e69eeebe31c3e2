#include "cli/tracker_flag.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/error.h"

namespace parkrl {

namespace {

struct TrackerKey {
  const char* name;
  double TrackerConfig::*field;
  double lo;
  double hi;
};

// The full mode's speed limit and the mask's braking (env/env_config.h).
constexpr TrackerKey kKeys[] = {
    {"cruise_forward_m_s", &TrackerConfig::cruise_forward_m_s, 0.1, 2.5},
    {"cruise_reverse_m_s", &TrackerConfig::cruise_reverse_m_s, 0.1, 2.5},
    {"final_approach_m_s", &TrackerConfig::final_approach_m_s, 0.1, 2.5},
    {"decel_m_s2", &TrackerConfig::decel_m_s2, 0.1, 2.5},
    {"tight_m_s", &TrackerConfig::tight_m_s, 0.1, 2.5},
    {"max_steer_wait_s", &TrackerConfig::max_steer_wait_s, 0.0, 10.0},
    {"preview_m", &TrackerConfig::preview_m, 0.0, 2.0},
    {"preview_s", &TrackerConfig::preview_s, 0.0, 2.0},
    {"steer_room_m", &TrackerConfig::steer_room_m, 0.0, 2.0},
    {"preview_reverse_m", &TrackerConfig::preview_reverse_m, 0.0, 2.0},
    {"preview_reverse_s", &TrackerConfig::preview_reverse_s, 0.0, 2.0},
};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

}  // namespace

std::string tracker_flag_keys() {
  std::string keys;
  for (const TrackerKey& k : kKeys) {
    keys += std::string(keys.empty() ? "" : ", ") + k.name + " [" + number(k.lo) + ", " + number(k.hi) + "]";
  }
  return keys;
}

TrackerConfig parse_tracker_flag(const std::string& text, TrackerConfig base) {
  std::istringstream pairs(text);
  std::string pair;
  while (std::getline(pairs, pair, ',')) {
    const size_t eq = pair.find('=');
    if (eq == std::string::npos) throw InputError("--tracker: '" + pair + "' is not KEY=VALUE (keys: " + tracker_flag_keys() + ")");
    const std::string key = pair.substr(0, eq);
    const std::string value = pair.substr(eq + 1);
    const TrackerKey* found = nullptr;
    for (const TrackerKey& k : kKeys) {
      if (key == k.name) found = &k;
    }
    if (!found) throw InputError("--tracker: unknown key '" + key + "' (keys: " + tracker_flag_keys() + ")");
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(v >= found->lo && v <= found->hi)) {
      throw InputError("--tracker: " + key + " must be a number in [" + number(found->lo) + ", " + number(found->hi) +
                       "], found '" + value + "'");
    }
    base.*(found->field) = v;
  }
  return base;
}

}  // namespace parkrl
