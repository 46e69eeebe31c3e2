// `parkrl drive --traffic KEY=VALUE,...`: the planner controller's settings
// against moving traffic (env/planner_driver.h): its speed planning
// (plan/traffic_yield.h), its escapes (plan/traffic_escape.h) and its
// replans around standing vehicles, so that each of them can be measured
// on and off (docs/traffic.md). 0/1 keys switch a part on or off.
#pragma once

#include <string>

#include "env/planner_driver.h"

namespace parkrl {

// `base` with the settings of `text` (empty: base). Throws InputError
// naming --traffic, the key and the value for an unknown key, a malformed
// pair or a value out of bounds.
PlannerDriverConfig parse_traffic_flag(const std::string& text, PlannerDriverConfig base);

// The keys it takes with their bounds, for the help text and errors.
std::string traffic_flag_keys();

}  // namespace parkrl
