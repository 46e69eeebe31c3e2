// parkrl scan: one range scan from a generated scenario, printed per ray and
// saved as a PCD file (PCL's writer) for the usual point-cloud tools - the
// debugging view of what the car's sensor sees.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "core/error.h"
#include "core/geometry.h"
#include "plan/checked_generator.h"
#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "scenario/vehicle_yaml.h"
#include "sim/point_cloud.h"
#include "sim/ray_scanner.h"
#include "sim/world.h"

namespace parkrl {

namespace {

struct ScanConfig {
  std::string scenario_file;
  uint64_t seed = 1;
  std::string sensor;   // preset name or a sensor YAML file; default: the scenario's
  std::string vehicle;  // preset name or a vehicle YAML file; default: the scenario's
  int drive_steps = 0;  // physics steps driven before the scan
  double speed_m_s = 1.0;
  double steer_rad = 0.0;
  std::string pcd_file;
};

constexpr int kMaxScanDriveSteps = 1'000'000;
constexpr double kMaxScanSpeedMS = 50.0;

bool is_yaml_path(const std::string& s) { return s.ends_with(".yaml") || s.ends_with(".yml"); }

int run_scan(const ScanConfig& cfg) {
  const ScenarioSpec spec = load_scenario_spec(cfg.scenario_file);
  const Scenario sc = make_generator(spec)->generate(cfg.seed);
  const std::string vehicle = cfg.vehicle.empty() ? sc.vehicle.preset : cfg.vehicle;
  const std::string sensor = cfg.sensor.empty() ? sc.sensor : cfg.sensor;
  const VehicleParams car = is_yaml_path(vehicle) ? load_vehicle_yaml(vehicle) : vehicle_preset(vehicle, "--vehicle");
  const RayLayout layout = is_yaml_path(sensor) ? load_ray_layout_yaml(sensor) : ray_layout_preset(sensor, "--sensor");
  World world(sc, car);
  VehicleControl u;
  u.speed_m_s = cfg.speed_m_s;
  u.steer_rad = cfg.steer_rad;
  for (int i = 0; i < cfg.drive_steps && !world.events().collision; ++i) world.step(u);
  RayScanner scanner(layout, cfg.seed);
  Scan scan;
  scanner.scan(world, &scan);
  const Pose2& p = world.state().pose;
  std::printf("scan: %s, %s sensor (%zu rays, %.1f m), car at (%.2f, %.2f) heading %.1f deg after %.2f s\n",
              sc.lot_name.c_str(), layout.name.c_str(), layout.rays.size(), layout.max_range_m, p.x_m, p.y_m,
              rad_to_deg(p.heading_rad), world.time_s());
  for (size_t i = 0; i < scan.range_m.size(); ++i) {
    const int hit = scan.hit_static[i];
    const int vehicle = scan.hit_moving[i];
    const char* what = hit >= 0 ? sc.statics[hit].id.c_str() : vehicle >= 0 ? sc.traffic.vehicles[vehicle].id.c_str() : "-";
    std::printf("  ray %2zu  %7.2f deg  %6.3f m  %s\n", i, rad_to_deg(layout.rays[i].angle_rad), scan.range_m[i], what);
  }
  if (!cfg.pcd_file.empty()) {
    write_scan_pcd(scan, cfg.pcd_file);
    std::printf("wrote %s (%d points, car frame)\n", cfg.pcd_file.c_str(), scan.hit_count());
  }
  return 0;
}

}  // namespace

CommandRun add_scan_command(CLI::App& app) {
  auto cfg = std::make_shared<ScanConfig>();
  app.add_option("--scenario", cfg->scenario_file, "scenario spec (YAML)")->required();
  app.add_option("--seed", cfg->seed, "scenario seed")->capture_default_str();
  app.add_option("--sensor", cfg->sensor, "sensor preset (rarlap, lidar64, lidar120, lidar120_low) or YAML file");
  app.add_option("--vehicle", cfg->vehicle, "vehicle preset (rarlap, passenger) or YAML file");
  app.add_option("--drive-steps", cfg->drive_steps, "physics steps to drive before scanning")->capture_default_str();
  app.add_option("--speed", cfg->speed_m_s, "target speed while driving (m/s)")->capture_default_str();
  app.add_option("--steer", cfg->steer_rad, "steering angle while driving (rad)")->capture_default_str();
  app.add_option("--pcd", cfg->pcd_file, "write the hit points as a PCD file");
  app.parse_complete_callback([cfg] {
    // Physics steps are cheap (docs/input_limits.md, "Flags"); the controls
    // within what a car can be asked (the vehicle clamps to its own limits).
    require_flag_in("--drive-steps", cfg->drive_steps, 0, kMaxScanDriveSteps);
    require_flag_within("--speed", cfg->speed_m_s, -kMaxScanSpeedMS, kMaxScanSpeedMS);
    require_flag_within("--steer", cfg->steer_rad, -kPi, kPi);
  });
  return [cfg] { return run_scan(*cfg); };
}

}  // namespace parkrl
