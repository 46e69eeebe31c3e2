// The shipped vehicle and sensor presets (code, so that a scenario that names
// one needs no file; scenarios/vehicles/*.yaml and scenarios/sensors/*.yaml
// hold the same values as editable YAML, checked equal by a test).
#pragma once

#include <string>
#include <vector>

#include "scenario/ray_layout.h"
#include "scenario/scenario.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

// Throws InputError naming `file`, `line`, `key` and the known names for an
// unknown preset.
VehicleParams vehicle_preset(const std::string& preset, const std::string& file, int line = 0,
                             const std::string& key = "vehicle");
VehicleDims vehicle_dims(const std::string& preset, const std::string& file, int line = 0);
std::vector<std::string> vehicle_preset_names();

RayLayout ray_layout_preset(const std::string& preset, const std::string& file, int line = 0,
                            const std::string& key = "sensor");
void check_sensor_preset(const std::string& preset, const std::string& file, int line = 0,
                         const std::string& key = "sensor");
std::vector<std::string> sensor_preset_names();

// N rays over 360 deg from the body centre, the first straight ahead.
RayLayout ring_layout(const std::string& name, int count, double max_range_m, double mount_height_m);

}  // namespace parkrl
