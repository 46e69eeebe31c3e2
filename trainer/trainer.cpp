#include "trainer/trainer.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "scenario/spec_yaml.h"
#include "trainer/agent.h"
#include "trainer/checkpoint.h"
#include "trainer/curriculum.h"
#include "trainer/parking_batch_env.h"
#include "trainer/tensorboard.h"

namespace parkrl {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::string duration_text(double s) {
  s = std::max(0.0, s);
  char b[32];
  if (s >= 3600) {
    std::snprintf(b, sizeof(b), "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  } else {
    std::snprintf(b, sizeof(b), "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  }
  return b;
}

// progress.csv: a header from the first row's keys; on resume, the rows
// after the checkpoint's step are dropped (they will be logged again).
class CsvLog {
 public:
  CsvLog(const fs::path& path, bool resume, int64_t resume_step) : path_(path) {
    if (resume && fs::exists(path)) {
      std::ifstream in(path);
      std::string line, kept;
      bool header = true;
      while (std::getline(in, line)) {
        if (header || std::stoll(line.substr(0, line.find(','))) <= resume_step) kept += line + "\n";
        header = false;
      }
      std::ofstream(path, std::ios::trunc) << kept;
      has_header_ = !kept.empty();
    }
    out_.open(path, std::ios::app);
  }
  void write(const LogRow& row) {
    if (!has_header_) {
      for (size_t i = 0; i < row.size(); ++i) out_ << (i ? "," : "") << row[i].first;
      out_ << "\n";
      has_header_ = true;
    }
    char b[40];
    for (size_t i = 0; i < row.size(); ++i) {
      std::snprintf(b, sizeof(b), "%.9g", row[i].second);
      out_ << (i ? "," : "") << b;
    }
    out_ << "\n";
    out_.flush();
  }

 private:
  fs::path path_;
  std::ofstream out_;
  bool has_header_ = false;
};

std::shared_ptr<Curriculum> make_curriculum(const TrainConfig& cfg) {
  CurriculumSpec spec = cfg.curriculum_file.empty() ? single_lesson(load_scenario_spec(cfg.scenario_file))
                                                    : load_curriculum(cfg.curriculum_file);
  return std::make_shared<Curriculum>(std::move(spec), cfg.seed);
}

std::vector<std::string> rng_strings(const std::vector<uint64_t>& s) {
  std::vector<std::string> out;
  for (uint64_t w : s) out.push_back(std::to_string(w));
  return out;
}

}  // namespace

TrainConfig checkpoint_config(const fs::path& run_dir, std::string* config_text) {
  const Checkpoint ck = load_checkpoint(run_dir);
  const Json state = Json::parse(ck.state_json);
  const std::string text = state.at("config_yaml").get<std::string>();
  if (config_text != nullptr) *config_text = text;
  TrainConfig cfg = parse_train_config(text, state.at("config_file").get<std::string>());
  cfg.total_steps = state.at("total_steps").get<int64_t>();
  return cfg;
}

TrainResult train(TrainConfig cfg, const TrainOptions& opt) {
  using clock = std::chrono::steady_clock;
  std::ostream* con = opt.console;
  const fs::path run = opt.out_dir;
  // 1. The run folder: new, replaced, or resumed from its checkpoint.
  Checkpoint resume_from;
  Json resume_state;
  if (opt.resume) {
    resume_from = load_checkpoint(run);
    resume_state = Json::parse(resume_from.state_json);
  } else {
    if (fs::exists(run) && !opt.overwrite) {
      throw InputError(run.string() + ": already exists; choose another --out, pass --overwrite, or --resume it");
    }
    fs::remove_all(run);
    fs::create_directories(run);
    std::ofstream(run / "config.yaml") << opt.config_text;
  }
  if (opt.total_steps_override > 0) cfg.total_steps = opt.total_steps_override;

  // 2. Environments, curriculum and agent.
  auto curriculum = make_curriculum(cfg);
  auto vec = std::make_unique<VecEnv>(cfg.env, curriculum, cfg.envs, cfg.seed, cfg.threads);
  ParkingBatchEnv env(std::move(vec));
  auto agent = make_agent(cfg, env.observation_size(), env.action_size());
  int64_t steps = 0;
  int64_t episodes_total = 0;
  if (opt.resume) {
    const std::string file = (checkpoint_dir(run) / "model.safetensors").string();
    agent->restore(resume_from.tensors, resume_state.at("agent").dump(), file);
    std::vector<uint64_t> rng;
    for (const Json& w : resume_state.at("env_rng")) rng.push_back(std::stoull(w.get<std::string>()));
    if (rng.size() != static_cast<size_t>(4 * cfg.envs)) throw_input_error(file, 0, "env RNG state does not match the env count");
    env.set_rng_state(rng);
    curriculum->set_state_json(resume_state.at("curriculum").dump(), file);
    steps = resume_state.at("step").get<int64_t>();
    episodes_total = resume_state.at("episodes").get<int64_t>();
  }
  env.reset();
  CsvLog csv(run / "progress.csv", opt.resume, steps);
  TensorBoardWriter tb(run.string());
  std::ofstream lessons_log(run / "curriculum.log", std::ios::app);

  auto save = [&] {
    Json state;
    state["format"] = "parkrl.checkpoint.v1";
    state["algo"] = to_string(cfg.algo);
    state["step"] = steps;
    state["total_steps"] = cfg.total_steps;
    state["episodes"] = episodes_total;
    state["config_file"] = fs::absolute(cfg.file).string();
    state["config_yaml"] = opt.config_text;
    state["observation_size"] = env.observation_size();
    state["action_size"] = env.action_size();
    state["agent"] = Json::parse(agent->state_json());
    state["env_rng"] = rng_strings(env.rng_state());
    state["curriculum"] = Json::parse(curriculum->state_json());
    state["lesson"] = curriculum->lesson_name(curriculum->lesson());
    save_checkpoint(run, agent->tensors(), state.dump());
    // Exact resumption: every checkpoint starts fresh episodes.
    env.reset();
    agent->on_env_reset();
  };

  // A new run has a loadable checkpoint from the start (the initial
  // weights), so that a divergence always leaves one behind.
  if (!opt.resume) save();

  // 3. The loop.
  TrainResult result;
  std::deque<EpisodeEnd> window;
  const auto t0 = clock::now();
  const int64_t start_steps = steps;
  int64_t next_log = (steps / cfg.log_every_steps + 1) * cfg.log_every_steps;
  int64_t next_checkpoint = (steps / cfg.checkpoint_every_steps + 1) * cfg.checkpoint_every_steps;
  LogRow agent_log;
  while (steps < cfg.total_steps) {
    const double progress = static_cast<double>(steps) / cfg.total_steps;
    EpisodeStats eps;
    steps += agent->iterate(env, steps, progress, &eps, &agent_log);
    episodes_total += eps.episodes;
    for (const EpisodeEnd& e : eps.ends) {
      window.push_back(e);
      if (static_cast<int>(window.size()) > cfg.stats_window_episodes) window.pop_front();
    }
    const std::string change = curriculum->observe(eps.ends, progress);
    if (!change.empty()) {
      const std::string line = "step " + std::to_string(steps) + ": " + change;
      lessons_log << line << "\n" << std::flush;
      if (con) *con << "curriculum: " << line << "\n";
    }
    // Divergence: stop before anything non-finite reaches a checkpoint.
    for (const auto& [key, value] : agent_log) {
      if (!std::isfinite(value)) {
        throw std::runtime_error("step " + std::to_string(steps) + ": " + key + " is not finite; training stopped, the last good checkpoint is kept in " +
                                 checkpoint_dir(run).string());
      }
    }
    if (!agent->finite()) {
      throw std::runtime_error("step " + std::to_string(steps) + ": a parameter is not finite; training stopped, the last good checkpoint is kept in " +
                               checkpoint_dir(run).string());
    }
    double ret = 0.0, succ = 0.0, coll = 0.0, len = 0.0;
    for (const EpisodeEnd& e : window) {
      ret += e.episode_return;
      succ += e.success;
      coll += e.collision;
      len += e.length;
    }
    const double w = std::max<size_t>(1, window.size());
    result.return_mean = ret / w;
    result.success_rate = succ / w;
    result.collision_rate = coll / w;
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    const double rate = (steps - start_steps) / std::max(wall, 1e-9);
    const bool stop = (opt.stop != nullptr && opt.stop->load()) ||
                      (opt.stop_after_steps > 0 && steps >= opt.stop_after_steps && steps < cfg.total_steps);
    if (steps >= next_log || steps >= cfg.total_steps || stop) {
      next_log += cfg.log_every_steps;
      LogRow row{{"step", static_cast<double>(steps)},
                 {"wall_s", wall},
                 {"steps_per_s", rate},
                 {"episodes", static_cast<double>(episodes_total)},
                 {"return_mean", result.return_mean},
                 {"success_rate", result.success_rate},
                 {"collision_rate", result.collision_rate},
                 {"length_mean", len / w},
                 {"lesson", static_cast<double>(curriculum->lesson())}};
      row.insert(row.end(), agent_log.begin(), agent_log.end());
      // Each level's recent success rate (the sampled mode decides on these).
      if (curriculum->levels() > 1) {
        const std::vector<double> levels = curriculum->level_success();
        for (int i = 0; i < curriculum->levels(); ++i) row.push_back({"success_" + curriculum->lesson_name(i), levels[i]});
      }
      csv.write(row);
      for (const auto& [key, value] : row) {
        if (key != "step") tb.scalar(key, value, steps);
      }
      if (con) {
        char line[256];
        std::snprintf(line, sizeof(line),
                      "step %10lld/%lld  %7.0f steps/s  ETA %s  return %9.2f  success %.2f  collision %.2f  lesson %s\n",
                      static_cast<long long>(steps), static_cast<long long>(cfg.total_steps), rate,
                      duration_text((cfg.total_steps - steps) / std::max(rate, 1e-9)).c_str(), result.return_mean,
                      result.success_rate, result.collision_rate,
                      curriculum->lesson_name(curriculum->lesson()).c_str());
        *con << line << std::flush;
      }
    }
    if (steps >= next_checkpoint || steps >= cfg.total_steps || stop) {
      next_checkpoint += cfg.checkpoint_every_steps;
      save();
    }
    if (stop) {
      result.interrupted = true;
      break;
    }
  }
  result.steps = steps;
  result.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  result.steps_per_s = (steps - start_steps) / std::max(result.wall_s, 1e-9);
  result.episodes = episodes_total;
  result.lesson = curriculum->lesson_name(curriculum->lesson());
  return result;
}

}  // namespace parkrl
