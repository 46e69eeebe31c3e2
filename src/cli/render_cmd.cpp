// parkrl render: bird's-eye images of episodes - one PNG each, a montage with
// outcome-coloured borders, an overlay of every trajectory on one lot, MP4
// animations - from an eval/drive folder (--from) or straight from a
// checkpoint (--checkpoint + --scenario); and learning curves from training
// logs (--curves).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/atomic_dir.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "cli/episode_caption.h"
#include "core/error.h"
#include "core/text_file.h"
#include "render/episode_view.h"
#include "render/montage.h"
#include "render/plot.h"
#include "render/video.h"
#include "scenario/episode_json.h"
#include "scenario/scenario_json.h"
#include "scenario/spec_yaml.h"
#include "trainer/evaluate.h"
#include "trainer/io/progress_log.h"
#include "trainer/stats/comparison.h"

namespace parkrl {

namespace fs = std::filesystem;

namespace {

struct RenderFlags {
  std::string from_dir;
  std::string run_dir;
  std::string scenario_file;
  int episodes = 16;
  uint64_t seed = 1000;
  bool deterministic = false;
  std::vector<std::string> curves;
  std::string out_dir;
  std::string colour = "speed";
  int footprint_every = 10;
  double zoom_margin_m = 6.0;
  std::vector<int> ray_steps{0, -1};
  bool overlay = false;
  int videos = 0;
  double fps = 10.0;
  int montage_columns = 4;
  bool overwrite = false;
};

struct Drawn {
  Episode episode;
  Scenario scenario;
};

// Episodes of a folder written by parkrl eval (episodes/) or parkrl drive:
// episode_NNN.json beside scenario_NNN.json.
std::vector<Drawn> read_episode_folder(const fs::path& dir, int limit) {
  const fs::path where = fs::is_directory(dir / "episodes") ? dir / "episodes" : dir;
  if (!fs::is_directory(where)) throw InputError(dir.string() + ": no such folder of episodes");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(where)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("episode_", 0) == 0 && e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(where.string() + ": no episode_*.json files");
  std::vector<Drawn> out;
  for (const fs::path& f : files) {
    if (static_cast<int>(out.size()) >= limit) break;
    const std::string id = f.stem().string().substr(std::string("episode_").size());
    const fs::path sc = where / ("scenario_" + id + ".json");
    if (!fs::exists(sc)) throw InputError(f.string() + ": its scenario " + sc.filename().string() + " is missing");
    out.push_back({episode_from_json(read_text_file(f.string()), f.string()),
                   scenario_from_json(read_text_file(sc.string()), sc.string())});
  }
  return out;
}

Series curve(const ProgressLog& log, const std::string& label, const std::string& column) {
  return {label, log.column("step"), log.has(column) ? log.column(column) : std::vector<double>{}};
}

// Learning curves of training logs, every log read (and checked) before the
// output folder is created.
int render_curves(const RenderFlags& f) {
  std::vector<PlotPanel> panels{{"episode return (training)", {}},
                                {"success rate (training)", {}, true, 0.0, 1.0},
                                {"collision rate (training)", {}, true, 0.0, 1.0},
                                {"curriculum lesson", {}}};
  for (const std::string& arg : f.curves) {
    const LabelledPath run = parse_labelled_path(arg);
    const ProgressLog log = read_progress_log(run.path);
    panels[0].series.push_back(curve(log, run.label, "return_mean"));
    panels[1].series.push_back(curve(log, run.label, "success_rate"));
    panels[2].series.push_back(curve(log, run.label, "collision_rate"));
    panels[3].series.push_back(curve(log, run.label, "lesson"));
  }
  StagedDir out(f.out_dir, f.overwrite);
  write_png(plot_panels(panels, PlotStyle{}), (out.path() / "learning_curves.png").string());
  out.commit();
  std::printf("render: learning curves of %zu runs\nwrote %s/learning_curves.png\n", f.curves.size(), f.out_dir.c_str());
  return 0;
}

void check_render_flags(const RenderFlags& f) {
  const int modes = !f.from_dir.empty() + !f.run_dir.empty() + !f.curves.empty();
  if (modes != 1) throw InputError("give exactly one of --from DIR, --checkpoint RUN (with --scenario) or --curves CSV...");
  if (f.colour != "speed" && f.colour != "gear") throw InputError("--colour must be speed or gear, found '" + f.colour + "'");
  require_flag_in("--episodes", f.episodes, 1, kMaxEpisodesFlag);
  if (f.out_dir.empty()) throw InputError("--out DIR is required");
  if (!f.run_dir.empty() && f.scenario_file.empty()) throw InputError("--checkpoint needs --scenario");
  // A margin beyond a lot's size shows the whole lot; a video player shows
  // no more than 120 frames per second.
  require_flag_within("--zoom", f.zoom_margin_m, 0.0, 1000.0);
  if (!(f.fps > 0.0 && f.fps <= 120.0)) throw InputError("--fps must be in (0, 120], found " + std::to_string(f.fps));
}

int run_render(const RenderFlags& f) {
  if (!f.curves.empty()) return render_curves(f);
  std::vector<Drawn> drawn;
  if (!f.from_dir.empty()) {
    drawn = read_episode_folder(f.from_dir, f.episodes);
  } else {
    LoadedPolicy policy = load_policy(f.run_dir);
    const ScenarioSpec spec = load_scenario_spec(f.scenario_file);
    EvalOptions options;  // no shot, no stall escape
    options.episodes = f.episodes;
    options.seed = f.seed;
    options.deterministic = f.deterministic;
    for (EvalEpisode& e : evaluate(policy, spec, options)) {
      drawn.push_back({std::move(e.episode), std::move(e.scenario)});
    }
  }
  StagedDir out(f.out_dir, f.overwrite);
  EpisodeStyle style;
  style.colour = f.colour == "gear" ? PathColour::kGear : PathColour::kSpeed;
  style.footprint_every = f.footprint_every;
  style.ray_steps = f.ray_steps;
  std::vector<Image> images;
  int successes = 0;
  for (size_t i = 0; i < drawn.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "episode_%03zu", i);
    EpisodeStyle one = style;
    if (f.zoom_margin_m > 0) one.view.window_m = episode_window(drawn[i].scenario, drawn[i].episode, f.zoom_margin_m);
    images.push_back(draw_episode(drawn[i].scenario, drawn[i].episode, one, episode_caption(drawn[i].episode)));
    write_png(images.back(), (out.path() / (std::string(name) + ".png")).string());
    successes += drawn[i].episode.outcome == EpisodeOutcome::kSuccess;
    if (static_cast<int>(i) < f.videos) {
      const int frames = write_episode_video(drawn[i].scenario, drawn[i].episode, one, episode_caption(drawn[i].episode),
                                             (out.path() / (std::string(name) + ".mp4")).string(), f.fps);
      std::printf("render: %s.mp4, %d frames\n", name, frames);
    }
  }
  std::vector<MontageCell> cells;
  for (size_t i = 0; i < images.size(); ++i) cells.push_back({&images[i], outcome_colour(drawn[i].episode.outcome)});
  write_png(montage(cells, f.montage_columns, 360), (out.path() / "montage.png").string());
  if (f.overlay) {
    std::vector<const Episode*> eps;
    for (const Drawn& d : drawn) eps.push_back(&d.episode);
    char caption[160];
    std::snprintf(caption, sizeof(caption), "%zu episodes, %d successes (lot of the first episode)", drawn.size(), successes);
    write_png(draw_overlay(drawn.front().scenario, eps, style, caption), (out.path() / "overlay.png").string());
  }
  out.commit();
  std::printf("render: %zu episodes (%d successes) -> %s (episode_NNN.png, montage.png%s%s)\n", drawn.size(), successes,
              f.out_dir.c_str(), f.overlay ? ", overlay.png" : "", f.videos > 0 ? ", episode_NNN.mp4" : "");
  return 0;
}

}  // namespace

CommandRun add_render_command(CLI::App& app) {
  auto f = std::make_shared<RenderFlags>();
  app.add_option("--from", f->from_dir, "a folder written by parkrl eval or drive");
  app.add_option("--checkpoint", f->run_dir, "roll out this run's policy (with --scenario)");
  app.add_option("--scenario", f->scenario_file, "scenario spec for --checkpoint");
  app.add_option("--episodes", f->episodes, "episodes to draw (rolled out, or the first N of --from)")->capture_default_str();
  app.add_option("--seed", f->seed, "evaluation seed for --checkpoint")->capture_default_str();
  app.add_flag("--deterministic", f->deterministic, "mean actions for --checkpoint (default: sampled)");
  app.add_option("--curves", f->curves, "progress.csv files (label=path allowed): learning curves")->expected(1, -1);
  app.add_option("--out", f->out_dir, "output folder")->required();
  app.add_option("--colour", f->colour, "path colour: speed | gear")->capture_default_str();
  app.add_option("--footprint-every", f->footprint_every, "car outline every K steps (0: none)")->capture_default_str();
  app.add_option("--ray-steps", f->ray_steps, "steps whose ray hits are drawn (negative: from the end)")->delimiter(',');
  app.add_option("--zoom", f->zoom_margin_m, "draw the path, start and target with this margin (m); 0: the whole lot")
      ->capture_default_str();
  app.add_flag("--overlay", f->overlay, "also every trajectory on one lot (overlay.png)");
  app.add_option("--videos", f->videos, "MP4 animations of the first N episodes")->capture_default_str();
  app.add_option("--fps", f->fps, "frames per second of the animations")->capture_default_str();
  app.add_option("--columns", f->montage_columns, "montage columns")->capture_default_str();
  app.add_flag("--overwrite", f->overwrite, "replace an existing --out folder");
  app.parse_complete_callback([f] { check_render_flags(*f); });
  return [f] { return run_render(*f); };
}

}  // namespace parkrl
