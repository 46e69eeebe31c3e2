// parkrl plan: Hybrid A* on generated scenarios, without the simulator.
// For each scenario seed it prints the outcome and writes path.json (poses
// with gears, length, cusps, expansions, planning time) and a bird's-eye
// PNG of the lot with the path coloured by gear, footprints along it and the
// goal, into a folder that appears whole.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "cli/atomic_dir.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "core/error.h"
#include "env/held_out_seeds.h"
#include "plan/checked_generator.h"
#include "plan/hybrid_astar.h"
#include "render/episode_view.h"
#include "scenario/generator.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"

namespace parkrl {

namespace {

struct PlanCmdConfig {
  std::string scenario_file = "scenarios/default.yaml";
  uint64_t seed = 1;
  int count = 1;
  std::string out_dir;
  bool overwrite = false;
  bool oracle = false;
  PlannerConfig planner;
};

nlohmann::ordered_json path_to_json(const Scenario& sc, const PlanResult& r) {
  nlohmann::ordered_json j;
  j["format"] = "parkrl.path.v1";
  j["scenario_seed"] = sc.seed;
  j["spec_name"] = sc.spec_name;
  j["target"] = sc.slots[static_cast<size_t>(sc.target.slot)].id;
  j["found"] = r.found;
  if (!r.found) j["why_not"] = r.why_not;
  j["length_m"] = r.path.length_m;
  j["cusps"] = r.path.cusps;
  j["shot_length_m"] = r.shot_length_m;
  j["expansions"] = r.expansions;
  j["planning_time_s"] = r.time_s;
  j["frame"] = "body centre, ground frame (x east, y north, heading counter-clockwise from +x)";
  nlohmann::ordered_json poses = nlohmann::ordered_json::array();
  for (const GearPose& p : r.path.poses) {
    poses.push_back({{"x_m", p.pose.x_m}, {"y_m", p.pose.y_m}, {"heading_rad", p.pose.heading_rad}, {"gear", p.gear}});
  }
  j["poses"] = std::move(poses);
  return j;
}

// The path as an Episode (one step a pose), so that the episode renderer draws it.
Episode path_as_episode(const Scenario& sc, const PlanResult& r) {
  Episode e;
  e.scenario_seed = sc.seed;
  e.spec_name = sc.spec_name;
  e.outcome = r.found ? EpisodeOutcome::kSuccess : EpisodeOutcome::kTimeout;
  EpisodeStep start;
  start.pose = sc.start;
  if (r.path.poses.empty()) e.steps.push_back(start);
  for (size_t i = 0; i < r.path.poses.size(); i += 2) {  // 10 cm apart
    EpisodeStep st;
    st.pose = r.path.poses[i].pose;
    st.gear = r.path.poses[i].gear;
    st.speed_m_s = st.gear;
    e.steps.push_back(std::move(st));
  }
  if (!r.path.poses.empty()) {
    EpisodeStep last;
    last.pose = r.path.poses.back().pose;
    last.gear = r.path.poses.back().gear;
    e.steps.push_back(last);
  }
  return e;
}

// Upper bounds of the flags: steering samples multiply every expansion's
// successors; the expansion bound is the feasibility oracle's
// (scenario specs' max_expansions). --count's bound is env/held_out_seeds.h's.
constexpr int kMaxSteerSamples = 101;
constexpr int kMaxPlanExpansions = 10'000'000;

// The planner flags within the ranges the planner supports, and bounded
// above, so that no flag asks for unbounded work or memory
// (docs/input_limits.md, "Flags").
void check_planner_flags(const PlannerConfig& p) {
  auto need = [](bool ok, const std::string& flag, double v, const std::string& range) {
    if (!ok) throw InputError(flag + " must be " + range + ", found " + std::to_string(v));
  };
  auto within = [&](double v, double lo, double hi, const std::string& flag, const std::string& range) {
    need(v >= lo && v <= hi, flag, v, range);
  };
  within(p.margin_m, 0.0, 0.5, "--margin", "in [0, 0.5]");
  within(p.slot_margin_m, 0.0, 0.5, "--slot-margin", "in [0, 0.5]");
  within(p.xy_resolution_m, 0.05, 5.0, "--xy-resolution", "in [0.05, 5]");
  within(p.heading_resolution_deg, 0.5, 90.0, "--heading-resolution", "in [0.5, 90]");
  within(p.primitive_length_m, 0.1, 10.0, "--primitive", "in [0.1, 10]");
  within(p.steer_samples, 1, kMaxSteerSamples, "--steer-samples", "in [1, " + std::to_string(kMaxSteerSamples) + "]");
  need(p.steer_limit_fraction > 0.0 && p.steer_limit_fraction <= 1.0, "--steer-fraction", p.steer_limit_fraction, "in (0, 1]");
  within(p.reverse_cost_factor, 1.0, 100.0, "--reverse-cost", "in [1, 100]");
  within(p.gear_change_cost_m, 0.0, 1000.0, "--cusp-cost", "in [0, 1000]");
  within(p.heuristic_weight, 1.0, 100.0, "--weight", "in [1, 100]");
  within(p.max_expansions, 1, kMaxPlanExpansions, "--max-expansions", "in [1, " + std::to_string(kMaxPlanExpansions) + "]");
  need(p.max_time_s > 0.0 && p.max_time_s <= 3600.0, "--max-time", p.max_time_s, "in (0, 3600]");
}

int run_plan(const PlanCmdConfig& cfg) {
  // The feasibility oracle's settings (specs' `feasibility:`) replace the planner flags.
  const PlannerConfig planner = cfg.oracle ? oracle_planner_config(FeasibilitySpec{}) : cfg.planner;
  const auto generator = make_generator(load_scenario_spec(cfg.scenario_file));
  std::unique_ptr<StagedDir> out;
  if (!cfg.out_dir.empty()) out = std::make_unique<StagedDir>(cfg.out_dir, cfg.overwrite);
  int found = 0;
  for (int i = 0; i < cfg.count; ++i) {
    const Scenario sc = generator->generate(cfg.seed + static_cast<uint64_t>(i));
    const VehicleParams vehicle = vehicle_preset(sc.vehicle.preset, cfg.scenario_file);
    const PlanResult r = HybridAStar(sc, vehicle, planner).plan(sc.start);
    found += r.found ? 1 : 0;
    std::printf("seed %llu  %s  %s  %.1f m  %d cusps  %d expansions  %.1f ms%s%s\n",
                static_cast<unsigned long long>(sc.seed), sc.slots[static_cast<size_t>(sc.target.slot)].id.c_str(),
                r.found ? "found  " : "no path", r.path.length_m, r.path.cusps, r.expansions, 1e3 * r.time_s,
                r.found ? "" : "  ", r.why_not.c_str());
    if (out) {
      const std::string stem = cfg.count == 1 ? "path" : "path_" + std::to_string(i);
      write_text(out->path() / (stem + ".json"), path_to_json(sc, r).dump(1) + "\n");
      write_text(out->path() / (stem + "_scenario.json"), scenario_to_json(sc));
      EpisodeStyle style;
      style.colour = PathColour::kGear;
      style.footprint_every = 10;  // a footprint every metre
      char caption[160];
      std::snprintf(caption, sizeof caption, "plan  seed %llu  %s  %.1f m  %d cusps  %.1f ms",
                    static_cast<unsigned long long>(sc.seed), r.found ? "found" : "no path", r.path.length_m,
                    r.path.cusps, 1e3 * r.time_s);
      write_png(draw_episode(sc, path_as_episode(sc, r), style, caption), (out->path() / (stem + ".png")).string());
    }
  }
  std::printf("plan: %d/%d paths found\n", found, cfg.count);
  if (out) {
    out->commit();
    std::printf("wrote %s\n", cfg.out_dir.c_str());
  }
  return 0;
}

}  // namespace

CommandRun add_plan_command(CLI::App& app) {
  auto cfg = std::make_shared<PlanCmdConfig>();
  app.add_option("--scenario", cfg->scenario_file, "scenario spec (YAML)")->capture_default_str();
  app.add_option("--seed", cfg->seed, "scenario seed (the seed field of a generated scenario)")->capture_default_str();
  app.add_option("--count", cfg->count, "plan this many scenarios, seeds seed .. seed + count - 1")->capture_default_str();
  app.add_option("--out", cfg->out_dir, "write path.json and path.png (path_<i>.* for several) here");
  app.add_flag("--overwrite", cfg->overwrite, "replace an existing --out folder");
  app.add_flag("--oracle", cfg->oracle,
               "plan as the feasibility oracle does (no clearance, full lock, 100000 expansions, no time limit)");
  app.add_option("--margin", cfg->planner.margin_m, "clearance kept to statics (m)")->capture_default_str();
  app.add_option("--max-expansions", cfg->planner.max_expansions, "search limit")->capture_default_str();
  app.add_option("--max-time", cfg->planner.max_time_s, "search time limit (s)")->capture_default_str();
  app.add_option("--slot-margin", cfg->planner.slot_margin_m, "clearance near the target slot (m)")->capture_default_str();
  app.add_option("--xy-resolution", cfg->planner.xy_resolution_m, "lattice cell (m)")->capture_default_str();
  app.add_option("--heading-resolution", cfg->planner.heading_resolution_deg, "lattice heading bin (deg)")->capture_default_str();
  app.add_option("--primitive", cfg->planner.primitive_length_m, "arc length of a motion primitive (m)")->capture_default_str();
  app.add_option("--steer-samples", cfg->planner.steer_samples, "steering angles per gear")->capture_default_str();
  app.add_option("--reverse-cost", cfg->planner.reverse_cost_factor, "cost factor of reversing")->capture_default_str();
  app.add_option("--cusp-cost", cfg->planner.gear_change_cost_m, "cost of a gear change (m)")->capture_default_str();
  app.add_option("--weight", cfg->planner.heuristic_weight, "heuristic weight")->capture_default_str();
  app.add_option("--steer-fraction", cfg->planner.steer_limit_fraction, "share of the steering limit planned with")
      ->capture_default_str();
  app.parse_complete_callback([cfg] {
    require_flag_in("--count", cfg->count, 1, kMaxGeneratedScenarios);
    if (!cfg->oracle) check_planner_flags(cfg->planner);
  });
  return [cfg] { return run_plan(*cfg); };
}

}  // namespace parkrl
