#include "plan/checked_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plan/hybrid_astar.h"
#include "plan/manoeuvre_path.h"
#include "scenario/vehicle_presets.h"

namespace parkrl {

PlannerConfig oracle_planner_config(const FeasibilitySpec& feasibility) {
  PlannerConfig config;
  config.margin_m = feasibility.margin_m;
  config.slot_margin_m = feasibility.margin_m;
  config.steer_limit_fraction = 1.0;  // the car's whole steering range: is there any way at all?
  config.max_expansions = feasibility.max_expansions;
  config.max_time_s = std::numeric_limits<double>::infinity();
  return config;
}

ScenarioCheck planner_check(const FeasibilitySpec& feasibility) {
  const PlannerConfig config = oracle_planner_config(feasibility);
  return [config](const Scenario& sc) -> std::string {
    const HybridAStar planner(sc, vehicle_preset(sc.vehicle.preset, sc.spec_name), config);
    const PlanResult r = planner.plan(sc.start);
    return r.found ? std::string() : r.why_not;
  };
}

PathStart planner_path_start(const FeasibilitySpec& feasibility) {
  PlannerConfig config;  // the clearances the route guide keeps, so the start is as clear as a route
  config.max_expansions = feasibility.max_expansions;
  config.max_time_s = std::numeric_limits<double>::infinity();
  return [config](Scenario& sc, double remaining) -> std::string {
    const HybridAStar planner(sc, vehicle_preset(sc.vehicle.preset, sc.spec_name), config);
    const PlanResult r = planner.plan(sc.start);
    if (!r.found) return r.why_not;
    const std::vector<GearPose>& poses = r.path.poses;
    const double along = (1.0 - std::clamp(remaining, 0.0, 1.0)) * static_cast<double>(poses.size() - 1);
    sc.start = poses[static_cast<size_t>(std::lround(along))].pose;
    return "";
  };
}

std::shared_ptr<const ScenarioGenerator> make_generator(const ScenarioSpec& spec, uint64_t occupancy_seed) {
  ScenarioCheck check;
  if (spec.feasibility.require_path) check = planner_check(spec.feasibility);
  PathStart path_start;
  if (spec.start.mode == StartMode::kPath) path_start = planner_path_start(spec.feasibility);
  ManoeuvrePath manoeuvre_path;
  if (spec.traffic.parking_manoeuvres) manoeuvre_path = planner_manoeuvre_path();
  return std::make_shared<const ScenarioGenerator>(spec, occupancy_seed, std::move(check), std::move(path_start),
                                                   std::move(manoeuvre_path));
}

}  // namespace parkrl
