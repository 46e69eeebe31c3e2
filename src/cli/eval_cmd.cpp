// parkrl eval: a trained policy on held-out scenarios (deterministic
// actions); prints the rates and errors, writes DIR/metrics.json and the
// episodes (JSON and bird's-eye PNGs).
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "cli/atomic_dir.h"
#include "cli/commands.h"
#include "core/error.h"
#include "render/episode_view.h"
#include "scenario/episode_json.h"
#include "scenario/spec_yaml.h"
#include "trainer/evaluate.h"

namespace parkrl {

namespace {

struct EvalFlags {
  std::string run_dir;
  std::string scenario_file;
  int episodes = 100;
  uint64_t seed = 1000;
  std::string out_dir;
  int images = 16;
  bool overwrite = false;
};

int run_eval(const EvalFlags& f) {
  if (f.episodes < 1) throw InputError("--episodes must be >= 1, found " + std::to_string(f.episodes));
  LoadedPolicy policy = load_policy(f.run_dir);
  const ScenarioSpec spec = load_scenario_spec(f.scenario_file);
  std::unique_ptr<StagedDir> out;
  if (!f.out_dir.empty()) out = std::make_unique<StagedDir>(f.out_dir, f.overwrite);
  const std::vector<EvalEpisode> eps = evaluate(*policy.agent, policy.config.env, spec, f.episodes, f.seed);
  int success = 0, collision = 0, oob = 0, timeout = 0;
  double pos = 0.0, head = 0.0, steps = 0.0, ret = 0.0;
  for (const EvalEpisode& e : eps) {
    success += e.success;
    collision += e.collision;
    oob += e.out_of_bounds;
    timeout += e.timeout;
    pos += e.episode.final_position_error_m;
    head += e.episode.final_heading_error_deg;
    steps += e.steps;
    ret += e.episode.episode_return;
  }
  const double n = static_cast<double>(eps.size());
  std::printf("eval: %s on %s, %d held-out episodes (seed %llu): success %.3f, collision %.3f, out of bounds %.3f, timeout %.3f; "
              "final distance %.2f m, heading error %.1f deg, %.0f steps, return %.1f\n",
              f.run_dir.c_str(), spec.name.c_str(), f.episodes, static_cast<unsigned long long>(f.seed), success / n,
              collision / n, oob / n, timeout / n, pos / n, head / n, steps / n, ret / n);
  if (out) {
    nlohmann::ordered_json m;
    m["format"] = "parkrl.metrics.v1";
    m["run"] = f.run_dir;
    m["scenario_file"] = f.scenario_file;
    m["episodes"] = f.episodes;
    m["seed"] = f.seed;
    m["success_rate"] = success / n;
    m["collision_rate"] = collision / n;
    m["out_of_bounds_rate"] = oob / n;
    m["timeout_rate"] = timeout / n;
    m["final_distance_m"] = pos / n;
    m["final_heading_error_deg"] = head / n;
    m["steps_per_episode"] = steps / n;
    m["return_mean"] = ret / n;
    write_text(out->path() / "metrics.json", m.dump(1) + "\n");
    for (size_t i = 0; i < eps.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof(name), "episode_%03zu", i);
      write_text(out->path() / (std::string(name) + ".json"), episode_to_json(eps[i].episode));
      if (static_cast<int>(i) < f.images) {
        char caption[160];
        std::snprintf(caption, sizeof(caption), "%s  %d steps  err %.2f m %.1f deg", to_string(eps[i].episode.outcome),
                      eps[i].steps, eps[i].episode.final_position_error_m, eps[i].episode.final_heading_error_deg);
        write_png(draw_episode(eps[i].scenario, eps[i].episode, BirdseyeStyle{}, caption),
                  (out->path() / (std::string(name) + ".png")).string());
      }
    }
    out->commit();
    std::printf("wrote %s\n", f.out_dir.c_str());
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
  app.add_option("--out", f->out_dir, "write metrics.json, episodes and images here");
  app.add_option("--images", f->images, "bird's-eye PNGs of the first N episodes")->capture_default_str();
  app.add_flag("--overwrite", f->overwrite, "replace an existing --out folder");
  return [f] { return run_eval(*f); };
}

}  // namespace parkrl
