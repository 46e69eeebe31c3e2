// Scenario <-> JSON text (nlohmann-json). Dumps are deterministic (fixed key
// order, shortest round-trip doubles), so the same scenario gives the same
// bytes. Parsing errors are InputErrors naming `file`.
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace parkrl {

std::string scenario_to_json(const Scenario& scenario);
Scenario scenario_from_json(const std::string& text, const std::string& file);

}  // namespace parkrl
