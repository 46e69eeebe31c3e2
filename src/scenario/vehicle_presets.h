// Footprints of the vehicle presets, which the generator needs to place a
// start pose clear of obstacles. The simulation owns the full presets.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace parkrl {

// Throws InputError naming `file` and the known names for an unknown preset.
VehicleDims vehicle_dims(const std::string& preset, const std::string& file);
// Sensor presets known to the simulator.
void check_sensor_preset(const std::string& preset, const std::string& file);
std::vector<std::string> vehicle_preset_names();

}  // namespace parkrl
