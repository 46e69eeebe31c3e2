// `parkrl drive --tracker KEY=VALUE,...`: the planner controller's path
// tracker settings (plan/path_tracker.h) that a fair planner row is tuned
// over (docs/tiers/tracker_sweep.md), each bounded by what the env's car can
// do: speeds up to the full mode's 2.5 m/s, braking up to the action mask's
// assumed 2.5 m/s^2.
#pragma once

#include <string>

#include "plan/path_tracker.h"

namespace parkrl {

// `base` with the settings of `text` ("cruise_forward_m_s=2.0,decel_m_s2=1.2";
// empty: base). Throws InputError naming --tracker, the key and the value
// for an unknown key, a malformed pair or a value out of bounds.
TrackerConfig parse_tracker_flag(const std::string& text, TrackerConfig base);

// The keys it takes with their bounds, for the help text and errors.
std::string tracker_flag_keys();

}  // namespace parkrl
