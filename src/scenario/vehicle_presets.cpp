#include "scenario/vehicle_presets.h"

#include "core/error.h"

namespace parkrl {

namespace {
struct Preset {
  const char* name;
  double length_m;
  double width_m;
};
// rarlap: the paper's 4 x 2 x 2 m car (rarlap.md). passenger: a typical
// passenger car (about 4.6 x 1.9 m; HOPE uses 4.69 x 1.94, peers.md).
constexpr Preset kPresets[] = {{"rarlap", 4.0, 2.0}, {"passenger", 4.6, 1.9}};
constexpr const char* kSensors[] = {"rarlap", "lidar64", "lidar120"};
}  // namespace

std::vector<std::string> vehicle_preset_names() {
  std::vector<std::string> names;
  for (const Preset& p : kPresets) names.emplace_back(p.name);
  return names;
}

VehicleDims vehicle_dims(const std::string& preset, const std::string& file) {
  std::string known;
  for (const Preset& p : kPresets) {
    if (preset == p.name) return {p.name, p.length_m, p.width_m};
    known += std::string(known.empty() ? "" : ", ") + p.name;
  }
  throw_input_error(file, 0, "key 'vehicle': unknown preset '" + preset + "' (known: " + known + ")");
}

void check_sensor_preset(const std::string& preset, const std::string& file) {
  std::string known;
  for (const char* s : kSensors) {
    if (preset == s) return;
    known += std::string(known.empty() ? "" : ", ") + s;
  }
  throw_input_error(file, 0, "key 'sensor': unknown preset '" + preset + "' (known: " + known + ")");
}

}  // namespace parkrl
