#include "plan/checked_generator.h"

#include <limits>

#include "plan/hybrid_astar.h"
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

std::shared_ptr<const ScenarioGenerator> make_generator(const ScenarioSpec& spec, uint64_t occupancy_seed) {
  ScenarioCheck check;
  if (spec.feasibility.require_path) check = planner_check(spec.feasibility);
  return std::make_shared<const ScenarioGenerator>(spec, occupancy_seed, std::move(check));
}

}  // namespace parkrl
