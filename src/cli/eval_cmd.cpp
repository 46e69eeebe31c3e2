// parkrl eval: a trained policy on held-out scenarios; prints the rates with
// their 95 % bootstrap intervals, writes DIR/metrics.json, DIR/metrics.md,
// every episode (JSON, CSV, its scenario) and bird's-eye PNGs.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "cli/atomic_dir.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "cli/episode_caption.h"
#include "cli/escape_flag.h"
#include "cli/mask_flag.h"
#include "core/error.h"
#include "render/episode_view.h"
#include "scenario/episode_json.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"
#include "trainer/evaluate.h"
#include "trainer/imitation.h"
#include "trainer/io/progress_log.h"
#include "trainer/stats/metrics.h"
#include "trainer/stats/metrics_report.h"

namespace parkrl {

namespace {

struct EvalFlags {
  std::string run_dir;
  std::string scenario_file;
  int episodes = 100;
  uint64_t seed = 1000;
  bool deterministic = false;
  std::string out_dir;
  int images = 16;
  bool overwrite = false;
  bool shot_assist = false;
  bool action_mask = false;
  bool mask_redirect = false;
  bool map_slot_edge = false;
  bool map_lot_bounds = false;
  std::string mask;  // the mask's settings for this evaluation (cli/mask_flag.h); turns it on
  bool stall_escape = false;
  std::string escape;  // the stall escape's settings (cli/escape_flag.h); turns it on
};

std::string print_estimate(const Estimate& e, double scale) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.2f [%.2f, %.2f]", e.value * scale, e.lo * scale, e.hi * scale);
  return b;
}

// What the report says of the run: the flags, and its training time when
// its logs can tell (a courtesy: a log without rows yet, a run that stopped
// before its first log line, leaves it unknown).
MetricsContext eval_context(const EvalFlags& f, const LoadedPolicy& policy) {
  MetricsContext ctx;
  ctx.run = f.run_dir;
  ctx.scenario_file = f.scenario_file;
  ctx.seed = f.seed;
  ctx.deterministic = f.deterministic;
  ctx.control = policy.config.env.control == ControlMode::kRarlap ? "rarlap" : "full";
  auto add = [&](bool on, const std::string& flag) {
    if (on) ctx.settings += (ctx.settings.empty() ? "" : " ") + flag;
  };
  add(f.action_mask, "--action-mask");
  add(f.mask_redirect, "--mask-redirect");
  add(!f.mask.empty(), "--mask " + f.mask);
  add(f.map_slot_edge, "--map-slot-edge");
  add(f.map_lot_bounds, "--map-lot-bounds");
  add(f.shot_assist, "--shot-assist");
  add(f.stall_escape, "--stall-escape");
  add(!f.escape.empty(), "--escape " + f.escape);
  const std::filesystem::path log = std::filesystem::path(f.run_dir) / "progress.csv";
  if (std::filesystem::exists(log)) {
    try {
      const TrainingTime t = training_time(read_progress_log(log));
      ctx.training_steps = t.steps;
      ctx.training_wall_s = t.wall_s;
    } catch (const InputError&) {
    }
  }
  const std::filesystem::path imitation_log = std::filesystem::path(f.run_dir) / "imitation.csv";
  if (std::filesystem::exists(imitation_log)) {
    try {
      for (const ImitationRound& r : read_imitation_log(imitation_log.string())) ctx.imitation_wall_s += r.wall_s;
    } catch (const InputError&) {
      ctx.imitation_wall_s = 0.0;
    }
  }
  return ctx;
}

// How often the stall escape ran, and how many of its episodes then parked:
// printed, and written beside the metrics.
void report_stall_escape(const EvalFlags& f, const std::vector<EvalEpisode>& eps, StagedDir* out) {
  int escapes = 0, episodes = 0, parked = 0;
  for (const EvalEpisode& e : eps) {
    escapes += e.stall_escapes;
    episodes += e.stall_escapes > 0 ? 1 : 0;
    parked += e.stall_escapes > 0 && e.success ? 1 : 0;
  }
  std::printf("eval: the stall escape ran %d times in %d of %d episodes, %d of which parked\n", escapes, episodes,
              f.episodes, parked);
  if (!out) return;
  const nlohmann::ordered_json stats{{"format", "parkrl.stall_escape.v1"},
                                     {"episodes", f.episodes},
                                     {"escapes", escapes},
                                     {"episodes_with_escapes", episodes},
                                     {"of_them_parked", parked}};
  write_text(out->path() / "stall_escape.json", stats.dump() + "\n");
}

// How often HOPE's shot took over and finished: printed, and written beside the metrics.
void report_shot_assist(const EvalFlags& f, const std::vector<EvalEpisode>& eps, StagedDir* out) {
  int took_over = 0, shots = 0, given_up = 0, shot_successes = 0, successes = 0;
  for (const EvalEpisode& e : eps) {
    took_over += e.shot_from_step >= 0 ? 1 : 0;
    shots += e.shots;
    given_up += e.shots_given_up;
    shot_successes += e.shot_finished && e.success ? 1 : 0;
    successes += e.success ? 1 : 0;
  }
  std::printf(
      "eval: the shot took over in %d of %d episodes (%d shots, %d given up) and finished %d of the %d successes\n",
      took_over, f.episodes, shots, given_up, shot_successes, successes);
  if (!out) return;
  const nlohmann::ordered_json stats{{"format", "parkrl.shot_assist.v1"},
                                     {"episodes", f.episodes},
                                     {"shot_took_over", took_over},
                                     {"shots", shots},
                                     {"shots_given_up", given_up},
                                     {"successes", successes},
                                     {"successes_finished_by_shot", shot_successes}};
  write_text(out->path() / "shot_assist.json", stats.dump() + "\n");
}

// The metrics, every episode (JSON, CSV, its scenario) and the first images' PNGs.
void write_eval_files(const EvalFlags& f, const std::vector<EvalEpisode>& eps, const EvalMetrics& m,
                      const std::vector<EpisodeSummary>& summaries, const MetricsContext& ctx, StagedDir& out) {
  write_text(out.path() / "metrics.json", metrics_to_json(m, summaries, ctx));
  write_text(out.path() / "metrics.md", metrics_to_markdown(m, ctx));
  const std::filesystem::path dir = out.path() / "episodes";
  std::filesystem::create_directories(dir);
  for (size_t i = 0; i < eps.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%03zu", i);
    write_text(dir / ("episode_" + std::string(name) + ".json"), episode_to_json(eps[i].episode));
    write_text(dir / ("episode_" + std::string(name) + ".csv"), episode_to_csv(eps[i].episode));
    write_text(dir / ("scenario_" + std::string(name) + ".json"), scenario_to_json(eps[i].scenario));
    if (static_cast<int>(i) < f.images) {
      EpisodeStyle style;
      style.view.window_m = episode_window(eps[i].scenario, eps[i].episode, 6.0);
      write_png(draw_episode(eps[i].scenario, eps[i].episode, style, episode_caption(eps[i].episode)),
                (out.path() / ("episode_" + std::string(name) + ".png")).string());
    }
  }
}

int run_eval(const EvalFlags& f) {
  LoadedPolicy policy = load_policy(f.run_dir);
  if (f.action_mask || f.mask_redirect) policy.config.env.action_mask.enabled = true;
  if (f.mask_redirect) policy.config.env.action_mask.redirect = true;
  policy.config.env.action_mask = parse_mask_flag(f.mask, policy.config.env.action_mask);
  if (f.map_slot_edge) policy.config.env.map_slot_edge = true;
  if (f.map_lot_bounds) policy.config.env.map_lot_bounds = true;
  const ScenarioSpec spec = load_scenario_spec(f.scenario_file);
  std::unique_ptr<StagedDir> out;
  if (!f.out_dir.empty()) out = std::make_unique<StagedDir>(f.out_dir, f.overwrite);
  StallEscapeConfig escape;
  escape.enabled = f.stall_escape;
  escape = parse_escape_flag(f.escape, escape);
  const std::vector<EvalEpisode> eps =
      evaluate(policy, spec, {f.episodes, f.seed, f.deterministic, f.shot_assist, escape});
  std::vector<EpisodeSummary> summaries;
  for (const EvalEpisode& e : eps) summaries.push_back(summarize(e.episode));
  const EvalMetrics m = compute_metrics(summaries, f.seed);
  const MetricsContext ctx = eval_context(f, policy);
  std::printf("eval: %s on %s, %d held-out episodes (seed %llu, %s actions%s): success %s %%, collision %s %%, "
              "out of bounds %.1f %%, timeout %.1f %%; final distance %.2f m, heading error %.1f deg, %.0f steps, return %.1f\n",
              f.run_dir.c_str(), spec.name.c_str(), f.episodes, static_cast<unsigned long long>(f.seed),
              f.deterministic ? "deterministic" : "sampled", !policy.config.env.action_mask.enabled ? ""
              : policy.config.env.action_mask.redirect                      ? ", action mask with redirects"
                                                                            : ", action mask",
              print_estimate(m.success_rate, 100).c_str(), print_estimate(m.collision_rate, 100).c_str(),
              100 * m.out_of_bounds_rate.value, 100 * m.timeout_rate.value, m.final_distance_m.value,
              m.final_heading_error_deg.value, m.steps.value, m.episode_return.value);
  if (m.with_traffic) std::printf("eval: collisions with moving traffic %.1f %%\n", 100 * m.moving_collision_rate.value);
  if (m.with_pedestrians) std::printf("eval: collisions with pedestrians %.1f %%\n", 100 * m.pedestrian_collision_rate.value);
  if (f.shot_assist) report_shot_assist(f, eps, out.get());
  if (escape.enabled) report_stall_escape(f, eps, out.get());
  if (out) {
    write_eval_files(f, eps, m, summaries, ctx, *out);
    out->commit();
    std::printf("wrote %s (metrics.md, metrics.json, episodes/)\n", f.out_dir.c_str());
  }
  return 0;
}

}  // namespace

CommandRun add_eval_command(CLI::App& app) {
  auto f = std::make_shared<EvalFlags>();
  app.add_option("--checkpoint", f->run_dir, "run folder with a checkpoint/")->required();
  app.add_option("--scenario", f->scenario_file, "scenario spec to evaluate on")->required();
  app.add_option("--episodes", f->episodes, "held-out episodes")->capture_default_str();
  app.add_option("--seed", f->seed, "evaluation seed (its scenario stream is never used in training)")->capture_default_str();
  app.add_flag("--deterministic", f->deterministic, "the policy's mean action (default: sampled, seeded)");
  app.add_option("--out", f->out_dir, "write metrics.json, metrics.md, episodes/ and images here");
  app.add_option("--images", f->images, "bird's-eye PNGs of the first N episodes")->capture_default_str();
  app.add_flag("--overwrite", f->overwrite, "replace an existing --out folder");
  app.add_flag("--action-mask", f->action_mask,
               "HOPE's action mask from the rays: the speed capped to what the car can brake from within the sensed "
               "free travel (env.action_mask, on for this evaluation)");
  app.add_flag("--mask-redirect", f->mask_redirect,
               "the action mask, and a blocked command becomes the nearest free arc of either gear "
               "(env.action_mask.redirect)");
  app.add_option("--mask", f->mask,
                 "the action mask, on, with these settings for this evaluation, KEY=VALUE,... (" + mask_flag_keys() +
                     "; redirect and lot_bounds 0/1)");
  app.add_flag("--map-slot-edge", f->map_slot_edge,
               "the target slot's back edge from the map drawn into the low rays as a curb (env.map_slot_edge)");
  app.add_flag("--map-lot-bounds", f->map_lot_bounds,
               "the lot's bounds from the map drawn into every ray as a wall (env.map_lot_bounds)");
  app.add_flag("--shot-assist", f->shot_assist,
               "HOPE's hybrid: a collision-free Reeds-Shepp shot to the target, once there is one, drives the rest");
  app.add_flag("--stall-escape", f->stall_escape,
               "seeded noise on the policy's action for a while when the car has stood or shuttled on one spot "
               "(env/stall_escape.h; no planner)");
  app.add_option("--escape", f->escape,
                 "the stall escape, on, with these settings for this evaluation, KEY=VALUE,... (" + escape_flag_keys() +
                     ")");
  app.parse_complete_callback([f] {
    require_flag_in("--episodes", f->episodes, 1, kMaxEpisodesFlag);
    require_flag_in("--images", f->images, 0, kMaxEpisodesFlag);
    parse_mask_flag(f->mask, ActionMaskConfig{});  // a bad key or value ends here, before any work
    parse_escape_flag(f->escape, StallEscapeConfig{});
  });
  return [f] { return run_eval(*f); };
}

}  // namespace parkrl
