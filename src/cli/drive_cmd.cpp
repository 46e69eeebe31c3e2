// parkrl drive: runs a built-in controller in the environment - `scripted`
// (Stanley into the slot), `planner` (Hybrid A* and a path tracker), `guide`
// (the guided observation's route and its tracker), `replan` (a fresh plan
// at every decision) and `standstill` (a fresh plan whenever the car stands):
// the planner-free parker's teachers, or `random` - prints
// each episode and the success rate, and optionally writes the episodes
// (JSON, CSV), bird's-eye images and metrics.json/md (parkrl eval's format)
// into a folder that appears whole.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <optional>

#include "cli/atomic_dir.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "cli/episode_caption.h"
#include "cli/tracker_flag.h"
#include "cli/traffic_flag.h"
#include "core/error.h"
#include "plan/checked_generator.h"
#include "env/held_out_seeds.h"
#include "env/parking_env.h"
#include "env/builtin_controllers.h"
#include "env/replan_teacher.h"
#include "trainer/train_config.h"
#include "render/episode_view.h"
#include "scenario/episode_json.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "scenario/yaml_reader.h"
#include "trainer/stats/metrics.h"
#include "trainer/stats/metrics_report.h"

namespace parkrl {

namespace {

struct DriveConfig {
  std::string controller = "scripted";
  std::string scenario_file = "scenarios/default.yaml";
  std::string mode = "full";
  std::string reward;  // default: mar for rarlap, pose for full
  int episodes = 10;
  int max_steps = 0;  // 0: the env's default
  int replan_every = 1;  // replan: decisions between fresh plans
  std::string tracker;   // planner: its tracker's settings (cli/tracker_flag.h)
  bool no_traffic_yield = false;  // planner: drive on blind to moving traffic
  std::string traffic;   // planner: its settings against moving traffic (cli/traffic_flag.h)
  std::string sensor;    // a sensor preset overriding the scenario's; empty: the scenario's
  bool action_mask = false;    // the rays' action mask over every controller's command (env.action_mask)
  bool mask_redirect = false;  // ... and its redirect of blocked arcs
  std::optional<double> mask_margin_m;       // the mask's margin; unset: its default
  std::optional<double> mask_slot_margin_m;  // its margin near the target slot; unset: none
  uint64_t seed = 1;
  std::string out_dir;
  bool overwrite = false;
};

// The env configuration of the flags (checked), and the controller.
EnvConfig drive_env_config(const DriveConfig& cfg, const Controller& controller) {
  const bool rarlap = cfg.mode == "rarlap";
  const RewardKind reward = parse_reward_kind(cfg.reward.empty() ? (rarlap ? "mar" : "pose") : cfg.reward, "--reward");
  EnvConfig env_cfg;
  if (rarlap) {
    env_cfg = rarlap_env_config(reward);
  } else {
    env_cfg.reward = reward;
  }
  if (controller.plans() && rarlap) {
    throw InputError("--controller " + cfg.controller + " drives the full mode (steering and signed speed), not --mode " +
                     cfg.mode);
  }
  if (cfg.max_steps > 0) env_cfg.max_steps = cfg.max_steps;
  if (cfg.controller == "guide") env_cfg.observation = ObservationKind::kGuided;  // the env plans and tracks its route
  env_cfg.sensor = cfg.sensor;
  env_cfg.action_mask.enabled = cfg.action_mask || cfg.mask_redirect;
  env_cfg.action_mask.redirect = cfg.mask_redirect;
  if (cfg.mask_margin_m) env_cfg.action_mask.margin_m = *cfg.mask_margin_m;
  if (cfg.mask_slot_margin_m) env_cfg.action_mask.slot_margin_m = *cfg.mask_slot_margin_m;
  return env_cfg;
}

// Episode `ep`'s files: the episode as JSON and CSV, its scenario, its bird's-eye PNG.
void write_episode_files(const StagedDir& out, int ep, const Episode& e, const Scenario& scenario,
                         const std::string& controller) {
  char name[32];
  std::snprintf(name, sizeof(name), "episode_%03d", ep);
  write_text(out.path() / (std::string(name) + ".json"), episode_to_json(e));
  write_text(out.path() / (std::string(name) + ".csv"), episode_to_csv(e));
  char scenario_name[32];
  std::snprintf(scenario_name, sizeof(scenario_name), "scenario_%03d.json", ep);
  write_text(out.path() / scenario_name, scenario_to_json(scenario));
  write_png(draw_episode(scenario, e, EpisodeStyle{}, episode_caption(e, controller + "  ")),
            (out.path() / (std::string(name) + ".png")).string());
}

// metrics.json and metrics.md (parkrl eval's format), and planner.json for a controller that plans.
void write_drive_metrics(const StagedDir& out, const DriveConfig& cfg, const std::vector<EpisodeSummary>& summaries,
                         const Controller& controller, double planning_s) {
  const EvalMetrics m = compute_metrics(summaries, cfg.seed);
  MetricsContext ctx;
  ctx.run = cfg.controller + " controller";
  ctx.scenario_file = cfg.scenario_file;
  ctx.seed = cfg.seed;
  ctx.control = cfg.mode;
  write_text(out.path() / "metrics.json", metrics_to_json(m, summaries, ctx));
  write_text(out.path() / "metrics.md", metrics_to_markdown(m, ctx));
  if (controller.plans()) {
    nlohmann::ordered_json stats{{"format", "parkrl.planner_stats.v1"},
                                 {"planning_time_ms_per_episode", 1e3 * planning_s / cfg.episodes}};
    if (!cfg.tracker.empty()) stats["tracker"] = cfg.tracker;  // the settings that differ from the defaults
    if (!cfg.traffic.empty()) stats["traffic"] = cfg.traffic;
    if (cfg.no_traffic_yield) stats["traffic_yield"] = false;
    write_text(out.path() / "planner.json", stats.dump() + "\n");
  }
}

// The counts' bounds (docs/input_limits.md, "Flags").
void check_drive_flags(const DriveConfig& cfg) {
  require_flag_in("--episodes", cfg.episodes, 1, kMaxEpisodesFlag);
  require_flag_in("--max-steps", cfg.max_steps, 0, kMaxEpisodeSteps);
  require_flag_in("--replan-every", cfg.replan_every, 1, kMaxReplanEvery);
  if (cfg.mode != "rarlap" && cfg.mode != "full") {
    throw InputError("--mode: unknown mode '" + cfg.mode + "' (known: rarlap, full)");
  }
  if (!cfg.sensor.empty()) check_sensor_preset(cfg.sensor, "--sensor");
  for (const auto& [flag, value] : {std::pair{"--mask-margin", cfg.mask_margin_m}, {"--mask-slot-margin", cfg.mask_slot_margin_m}}) {
    if (!value) continue;
    if (!cfg.action_mask && !cfg.mask_redirect) {
      throw InputError(std::string(flag) + ": sets a margin of the action mask; add --action-mask or --mask-redirect");
    }
    if (!(*value >= 0.0 && *value <= 1.0)) {
      throw InputError(std::string(flag) + ": must be in [0, 1] m, found " + yaml_number(*value));
    }
  }
  if (!cfg.tracker.empty()) {
    if (cfg.controller != "planner") throw InputError("--tracker: only --controller planner drives the path tracker it sets");
    parse_tracker_flag(cfg.tracker, TrackerConfig{});
  }
  if (!cfg.traffic.empty()) {
    if (cfg.controller != "planner") throw InputError("--traffic: only --controller planner has the settings it sets");
    parse_traffic_flag(cfg.traffic, PlannerDriverConfig{});
  }
  if (cfg.no_traffic_yield && cfg.controller != "planner") {
    throw InputError("--no-traffic-yield: only --controller planner waits for moving traffic");
  }
}

int run_drive(const DriveConfig& cfg) {
  BuiltinControllerOptions options;  // planning: the env's default guide settings, as the full mode's
  options.replan_every = cfg.replan_every;
  options.seed = cfg.seed;
  options.planner.tracker = parse_tracker_flag(cfg.tracker, options.planner.tracker);
  options.planner = parse_traffic_flag(cfg.traffic, options.planner);
  options.planner.yield_to_traffic = !cfg.no_traffic_yield;
  const std::unique_ptr<Controller> controller = make_builtin_controller(cfg.controller, options);
  const EnvConfig env_cfg = drive_env_config(cfg, *controller);
  auto sampler = std::make_shared<GeneratorSampler>(make_generator(load_scenario_spec(cfg.scenario_file)));
  ParkingEnv env(env_cfg, sampler, cfg.seed);
  env.set_recording(true);
  std::unique_ptr<StagedDir> out;
  if (!cfg.out_dir.empty()) out = std::make_unique<StagedDir>(cfg.out_dir, cfg.overwrite);

  std::vector<float> obs(env.spec().observation_size);
  int successes = 0;
  int collisions = 0, moving_collisions = 0, pedestrian_collisions = 0;  // told apart on lots with traffic
  bool traffic = false, pedestrians = false;
  double total_steps = 0.0;
  double planning_s = 0.0;  // the planner's search time, replans included
  std::vector<EpisodeSummary> summaries;
  for (int ep = 0; ep < cfg.episodes; ++ep) {
    // Held-out scenarios, the same that `parkrl eval --seed` draws.
    const uint64_t scenario_seed = eval_scenario_seed(cfg.seed, ep);
    env.reset_to(sampler->sample(scenario_seed), scenario_seed, obs.data());
    const StepResult r = rollout(env, *controller, obs.data());
    const Episode& e = env.episode();
    summaries.push_back(summarize(e));
    successes += r.info.success ? 1 : 0;
    collisions += e.outcome == EpisodeOutcome::kCollision ? 1 : 0;
    moving_collisions += e.collision_moving ? 1 : 0;
    pedestrian_collisions += e.collision_pedestrian ? 1 : 0;
    traffic = traffic || e.with_traffic;
    pedestrians = pedestrians || e.with_pedestrians;
    total_steps += r.info.episode_length;
    std::printf("episode %3d  seed %20llu  %-13s  %4d steps  return %9.2f  position error %5.2f m  heading error %5.1f deg%s%s\n",
                ep, static_cast<unsigned long long>(e.scenario_seed), to_string(e.outcome), r.info.episode_length,
                e.episode_return, e.final_position_error_m, e.final_heading_error_deg, e.parked ? "  parked" : "",
                e.collision_pedestrian ? "  (a pedestrian)" : e.collision_moving ? "  (moving traffic)" : "");
    if (controller->plans()) {
      planning_s += controller->planning_time_s();
      std::printf("             %s\n", controller->planning_note().c_str());
    }
    if (out) write_episode_files(*out, ep, e, env.world().scenario(), cfg.controller);
  }
  std::printf("drive: %s controller, %s mode, %s reward: %d/%d successes (%.0f %%), %.1f steps per episode\n",
              cfg.controller.c_str(), cfg.mode.c_str(), to_string(env_cfg.reward), successes, cfg.episodes,
              100.0 * successes / cfg.episodes, total_steps / cfg.episodes);
  if (traffic && pedestrians) {
    std::printf("drive: %d collisions, %d of them with moving traffic, %d of those with pedestrians\n", collisions,
                moving_collisions, pedestrian_collisions);
  } else if (traffic) {
    std::printf("drive: %d collisions, %d of them with moving traffic\n", collisions, moving_collisions);
  }
  if (controller->plans()) std::printf("drive: planning %.1f ms per episode\n", 1e3 * planning_s / cfg.episodes);
  if (out) {
    write_drive_metrics(*out, cfg, summaries, *controller, planning_s);
    out->commit();
    std::printf("wrote %s\n", cfg.out_dir.c_str());
  }
  return 0;
}

}  // namespace

CommandRun add_drive_command(CLI::App& app) {
  auto cfg = std::make_shared<DriveConfig>();
  app.add_option("--controller", cfg->controller, "scripted | planner (Hybrid A* + tracker) | guide (the guided observation's route and its tracker) | replan (a fresh plan at every decision) | standstill (a fresh plan whenever the car stands) | random")->capture_default_str();
  app.add_option("--scenario", cfg->scenario_file, "scenario spec (YAML)")->capture_default_str();
  app.add_option("--mode", cfg->mode, "control mode: rarlap | full")->capture_default_str();
  app.add_option("--reward", cfg->reward, "gor | dpr | mar | pose (default: mar for rarlap, pose for full)");
  app.add_option("--episodes", cfg->episodes, "episodes to drive")->capture_default_str();
  app.add_option("--seed", cfg->seed, "held-out scenario seed (the same scenarios as parkrl eval --seed)")->capture_default_str();
  app.add_option("--max-steps", cfg->max_steps, "decisions per episode before a timeout (0: the env's 300, 400 in rarlap mode)")
      ->capture_default_str();
  app.add_option("--replan-every", cfg->replan_every, "replan: decisions between fresh plans")->capture_default_str();
  app.add_option("--tracker", cfg->tracker, "planner: its path tracker's settings, KEY=VALUE,... (" + tracker_flag_keys() + ")");
  app.add_flag("--no-traffic-yield", cfg->no_traffic_yield,
               "planner: no speed planning against moving traffic (it drives its route blind to it)");
  app.add_option("--traffic", cfg->traffic,
                 "planner: its settings against moving traffic, KEY=VALUE,... (" + traffic_flag_keys() + "; 0/1 switch a part)");
  app.add_option("--sensor", cfg->sensor, "a sensor preset in place of the scenario's (for example lidar120_low)");
  app.add_flag("--action-mask", cfg->action_mask,
               "the rays' action mask over the controller's command: its speed capped to the arc's sensed free travel");
  app.add_flag("--mask-redirect", cfg->mask_redirect, "the mask, and a blocked arc becomes the nearest free one");
  app.add_option("--mask-margin", cfg->mask_margin_m, "the mask's clearance to the sensed hits, m (default: 0.1)");
  app.add_option("--mask-slot-margin", cfg->mask_slot_margin_m,
                 "the mask's clearance within 1.5 m of the target slot, m (default: --mask-margin's)");
  app.add_option("--out", cfg->out_dir, "write episodes (JSON, CSV) and images here");
  app.add_flag("--overwrite", cfg->overwrite, "replace an existing --out folder");
  app.parse_complete_callback([cfg] { check_drive_flags(*cfg); });
  return [cfg] { return run_drive(*cfg); };
}

}  // namespace parkrl
