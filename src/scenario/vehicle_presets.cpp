#include "scenario/vehicle_presets.h"

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/geometry.h"

namespace parkrl {

const char* to_string(DriveAxle v) {
  switch (v) {
    case DriveAxle::kRear: return "rear";
    case DriveAxle::kFront: return "front";
    case DriveAxle::kAll: return "all";
  }
  return "?";
}

namespace {

// A typical passenger car: about 4.6 x 1.9 m, wheelbase 2.75 m, 35 deg of
// steering, 1500 kg (HOPE's car is 4.69 x 1.94 m, wheelbase 2.8 m; docs/peers.md).
VehicleParams passenger() { return VehicleParams{}; }

// The paper's 4 x 2 x 2 m car (docs/rarlap/paper.md). Its wheelbase, mass and steering
// limit are not published; these are a compact car's.
VehicleParams rarlap_car() {
  VehicleParams v;
  v.name = "rarlap";
  v.length_m = 4.0;
  v.width_m = 2.0;
  v.height_m = 2.0;
  v.com_height_m = 0.6;
  v.wheelbase_m = 2.6;
  v.track_m = 1.7;
  return v;
}

// The paper's 10 rays (docs/rarlap/paper.md): 4 front and 4 rear rays 25 deg apart,
// one per side at 65 deg from the outermost front ray, 8 m. They start at the
// body centre, as in the shipped script (which subtracts the half length).
RayLayout rarlap_rays() {
  RayLayout l;
  l.name = "rarlap";
  l.max_range_m = 8.0;
  l.mount_height_m = 0.5;
  const double front_deg[] = {-37.5, -12.5, 12.5, 37.5};
  for (double a : front_deg) l.rays.push_back({0.0, 0.0, deg_to_rad(a)});
  for (double a : front_deg) l.rays.push_back({0.0, 0.0, deg_to_rad(180.0 + a)});
  l.rays.push_back({0.0, 0.0, deg_to_rad(37.5 + 65.0)});
  l.rays.push_back({0.0, 0.0, deg_to_rad(-37.5 - 65.0)});
  return l;
}

struct VehicleEntry {
  const char* name;
  VehicleParams (*make)();
};
constexpr VehicleEntry kVehicles[] = {{"rarlap", rarlap_car}, {"passenger", passenger}};

// Lidar rings: 10 m like HOPE's 120-ray lidar (docs/peers.md).
RayLayout lidar64() { return ring_layout("lidar64", 64, 10.0, 0.5); }
RayLayout lidar120() { return ring_layout("lidar120", 120, 10.0, 0.5); }
// The same ring mounted below the curbs (sim_config.h: 0.15 m), as a
// bumper-level scanner would be: it sees everything lidar120 sees (every
// other static stands from the ground up) and the curbs too, so that the
// action mask, which reads only the rays, can stop the car short of them.
RayLayout lidar120_low() { return ring_layout("lidar120_low", 120, 10.0, 0.1); }
struct SensorEntry {
  const char* name;
  RayLayout (*make)();
};
constexpr SensorEntry kSensors[] = {{"rarlap", rarlap_rays}, {"lidar64", lidar64}, {"lidar120", lidar120}, {"lidar120_low", lidar120_low}};

template <typename Entries>
std::string known_names(const Entries& entries) {
  std::string known;
  for (const auto& e : entries) known += std::string(known.empty() ? "" : ", ") + e.name;
  return known;
}

}  // namespace

RayLayout ring_layout(const std::string& name, int count, double max_range_m, double mount_height_m) {
  RayLayout l;
  l.name = name;
  l.max_range_m = max_range_m;
  l.mount_height_m = mount_height_m;
  for (int i = 0; i < count; ++i) l.rays.push_back({0.0, 0.0, 2.0 * std::numbers::pi * i / count});
  return l;
}

std::vector<std::string> vehicle_preset_names() {
  std::vector<std::string> names;
  for (const auto& e : kVehicles) names.emplace_back(e.name);
  return names;
}

VehicleParams vehicle_preset(const std::string& preset, const std::string& file, int line, const std::string& key) {
  for (const auto& e : kVehicles) {
    if (preset == e.name) return e.make();
  }
  throw_input_error(file, line, "key '" + key + "': unknown preset '" + preset + "' (known: " + known_names(kVehicles) + ")");
}

VehicleDims vehicle_dims(const std::string& preset, const std::string& file, int line) {
  const VehicleParams v = vehicle_preset(preset, file, line);
  return {v.name, v.length_m, v.width_m};
}

std::vector<std::string> sensor_preset_names() {
  std::vector<std::string> names;
  for (const auto& e : kSensors) names.emplace_back(e.name);
  return names;
}

RayLayout ray_layout_preset(const std::string& preset, const std::string& file, int line, const std::string& key) {
  for (const auto& e : kSensors) {
    if (preset == e.name) return e.make();
  }
  throw_input_error(file, line, "key '" + key + "': unknown preset '" + preset + "' (known: " + known_names(kSensors) + ")");
}

void check_sensor_preset(const std::string& preset, const std::string& file, int line, const std::string& key) {
  ray_layout_preset(preset, file, line, key);
}

}  // namespace parkrl
