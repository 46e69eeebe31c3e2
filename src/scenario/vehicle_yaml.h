// VehicleParams and RayLayout <-> YAML. A file may start from a preset
// (`preset: passenger`) and override fields; unknown keys, wrong types and
// impossible values are InputErrors "file:line: key 'a': what".
#pragma once

#include <string>

#include "scenario/ray_layout.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

VehicleParams parse_vehicle_yaml(const std::string& yaml_text, const std::string& file);
VehicleParams load_vehicle_yaml(const std::string& path);
std::string vehicle_to_yaml(const VehicleParams& v);

// Rays come from `ring: {count: N}` (N rays over 360 deg) or from a list
// `rays: [{angle_deg: a, x_m: 0, y_m: 0}, ...]`.
RayLayout parse_ray_layout_yaml(const std::string& yaml_text, const std::string& file);
RayLayout load_ray_layout_yaml(const std::string& path);
std::string ray_layout_to_yaml(const RayLayout& l);

}  // namespace parkrl
