#include "scenario/vehicle_yaml.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "core/text_file.h"
#include "core/geometry.h"
#include "scenario/vehicle_presets.h"
#include "scenario/yaml_reader.h"

#include "spec_limits.h"

namespace parkrl {

namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The number fields of VehicleParams in file order, once for reading,
// checking and writing. `may_be_zero`: checked >= 0 instead of > 0.
struct NumberField {
  const char* key;
  double VehicleParams::*member;
  bool may_be_zero;
};
constexpr NumberField kBodyFields[] = {
    {"length_m", &VehicleParams::length_m, false},
    {"width_m", &VehicleParams::width_m, false},
    {"height_m", &VehicleParams::height_m, false},
    {"ground_clearance_m", &VehicleParams::ground_clearance_m, true},
    {"chassis_mass_kg", &VehicleParams::chassis_mass_kg, false},
    {"com_height_m", &VehicleParams::com_height_m, false},
    {"wheelbase_m", &VehicleParams::wheelbase_m, false},
    {"track_m", &VehicleParams::track_m, false},
    {"wheel_radius_m", &VehicleParams::wheel_radius_m, false},
    {"wheel_mass_kg", &VehicleParams::wheel_mass_kg, false},
    {"tyre_friction", &VehicleParams::tyre_friction, false},
    {"suspension_stiffness_n_m", &VehicleParams::suspension_stiffness_n_m, false},
    {"suspension_damping_n_s_m", &VehicleParams::suspension_damping_n_s_m, false},
    {"max_steer_rad", &VehicleParams::max_steer_rad, false},
    {"steer_rate_rad_s", &VehicleParams::steer_rate_rad_s, false},
};
// After `drive`.
constexpr NumberField kDriveFields[] = {
    {"max_speed_m_s", &VehicleParams::max_speed_m_s, false},
    {"max_reverse_speed_m_s", &VehicleParams::max_reverse_speed_m_s, false},
    {"max_drive_torque_n_m", &VehicleParams::max_drive_torque_n_m, false},
    {"max_brake_torque_n_m", &VehicleParams::max_brake_torque_n_m, false},
    {"rolling_torque_n_m", &VehicleParams::rolling_torque_n_m, true},
};

void read_fields(MapReader& r, VehicleParams& v, const auto& fields) {
  for (const NumberField& f : fields) r.number(f.key, v.*f.member);
}
void check_fields(MapReader& r, const VehicleParams& v, const auto& fields) {
  for (const NumberField& f : fields) {
    const double value = v.*f.member;
    if (f.may_be_zero) {
      check(value >= 0.0, r, f.key, "must be >= 0, found " + format_number(value));
    } else {
      check(value > 0.0, r, f.key, "must be > 0, found " + format_number(value));
    }
  }
}
void write_fields(YAML::Emitter& out, const VehicleParams& v, const auto& fields) {
  for (const NumberField& f : fields) out << YAML::Key << f.key << YAML::Value << yaml_number(v.*f.member);
}

}  // namespace

VehicleParams parse_vehicle_yaml(const std::string& text, const std::string& file) {
  MapReader r(parse_yaml(text, file), file, "");
  std::string preset = "passenger";
  r.text("preset", preset);
  VehicleParams v = vehicle_preset(preset, file);
  r.text("name", v.name);
  read_fields(r, v, kBodyFields);
  r.choice("drive", v.drive, {DriveAxle::kRear, DriveAxle::kFront, DriveAxle::kAll});
  read_fields(r, v, kDriveFields);
  check_fields(r, v, kBodyFields);
  check_fields(r, v, kDriveFields);
  check_within(r, "length_m", v.length_m, 0.0, spec_limits::kMaxVehicleLengthM);
  check_within(r, "width_m", v.width_m, 0.0, spec_limits::kMaxVehicleWidthM);
  check_within(r, "height_m", v.height_m, 0.0, spec_limits::kMaxVehicleHeightM);
  check(v.wheelbase_m < v.length_m, r, "wheelbase_m", "must be shorter than length_m");
  check(v.track_m < v.width_m, r, "track_m", "must be narrower than width_m");
  check(v.max_steer_rad < deg_to_rad(60.0), r, "max_steer_rad", "must be < 60 deg (1.047 rad)");
  check(v.com_height_m > v.wheel_radius_m * 0.5 && v.com_height_m < v.ground_clearance_m + v.height_m, r,
        "com_height_m", "must lie between half the wheel radius and the roof");
  check(v.ground_clearance_m < 2.0 * v.wheel_radius_m, r, "ground_clearance_m", "must be below the wheel tops");
  r.finish();
  return v;
}

VehicleParams load_vehicle_yaml(const std::string& path) { return parse_vehicle_yaml(read_text_file(path), path); }

std::string vehicle_to_yaml(const VehicleParams& v) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << v.name;
  write_fields(out, v, kBodyFields);
  out << YAML::Key << "drive" << YAML::Value << to_string(v.drive);
  write_fields(out, v, kDriveFields);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

RayLayout parse_ray_layout_yaml(const std::string& text, const std::string& file) {
  MapReader r(parse_yaml(text, file), file, "");
  RayLayout l;
  if (r.has("preset")) {
    std::string preset;
    r.text("preset", preset);
    l = ray_layout_preset(preset, file);
  }
  r.text("name", l.name);
  r.number("max_range_m", l.max_range_m);
  r.number("mount_height_m", l.mount_height_m);
  r.number("noise_std_m", l.noise_std_m);
  r.number("dropout", l.dropout);
  check(l.max_range_m > 0.0, r, "max_range_m", "must be > 0");
  check(l.mount_height_m > 0.0, r, "mount_height_m", "must be > 0");
  check(l.noise_std_m >= 0.0, r, "noise_std_m", "must be >= 0");
  check(l.dropout >= 0.0 && l.dropout < 1.0, r, "dropout", "must be in [0, 1)");
  if (r.has("ring") && r.has("rays")) r.fail(r.take("rays"), "rays", "give either 'ring' or 'rays', not both");
  r.map("ring", [&](MapReader& ring) {
    int count = 0;
    ring.integer("count", count);
    check(count >= 1 && count <= 4096, ring, "count", "must be in [1, 4096]");
    l.rays = ring_layout(l.name, count, l.max_range_m, l.mount_height_m).rays;
  });
  if (r.has("rays")) {
    const YAML::Node list = r.take("rays");
    if (!list.IsSequence() || list.size() == 0) r.fail(list, "rays", "must be a non-empty list");
    l.rays.clear();
    for (size_t i = 0; i < list.size(); ++i) {
      MapReader ray(list[i], file, "rays[" + std::to_string(i) + "]");
      double angle_deg = 0.0;
      RaySpec spec;
      check(ray.has("angle_deg"), ray, "angle_deg", "is required");
      ray.number("angle_deg", angle_deg);
      ray.number("x_m", spec.x_m);
      ray.number("y_m", spec.y_m);
      spec.angle_rad = deg_to_rad(angle_deg);
      ray.finish();
      l.rays.push_back(spec);
    }
  }
  if (l.rays.empty()) r.fail(r.node(), "rays", "no rays: give 'preset', 'ring' or 'rays'");
  r.finish();
  return l;
}

RayLayout load_ray_layout_yaml(const std::string& path) { return parse_ray_layout_yaml(read_text_file(path), path); }

std::string ray_layout_to_yaml(const RayLayout& l) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << l.name;
  out << YAML::Key << "max_range_m" << YAML::Value << yaml_number(l.max_range_m);
  out << YAML::Key << "mount_height_m" << YAML::Value << yaml_number(l.mount_height_m);
  out << YAML::Key << "noise_std_m" << YAML::Value << yaml_number(l.noise_std_m);
  out << YAML::Key << "dropout" << YAML::Value << yaml_number(l.dropout);
  out << YAML::Key << "rays" << YAML::Value << YAML::BeginSeq;
  for (const RaySpec& ray : l.rays) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "angle_deg" << YAML::Value << yaml_number(rad_to_deg(ray.angle_rad));
    out << YAML::Key << "x_m" << YAML::Value << yaml_number(ray.x_m);
    out << YAML::Key << "y_m" << YAML::Value << yaml_number(ray.y_m);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace parkrl
