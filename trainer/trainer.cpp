#include "trainer/trainer.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <deque>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/json_text.h"
#include "core/rng.h"
#include "core/text_file.h"
#include "scenario/spec_yaml.h"
#include "trainer/agent.h"
#include "trainer/checkpoint.h"
#include "trainer/communicator.h"
#include "trainer/curriculum.h"
#include "trainer/imitation.h"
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

// The step that starts a progress.csv row; InputError naming the file and line otherwise.
int64_t row_step(const fs::path& path, int line_number, const std::string& line) {
  const std::string field = line.substr(0, line.find(','));
  int64_t step = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), step);
  if (ec != std::errc() || end != field.data() + field.size()) {
    throw_input_error(path.string(), line_number, "expected the step first in the row, found '" + field + "'");
  }
  return step;
}

// progress.csv: a header from the first row's keys; on resume, the rows
// after the checkpoint's step are dropped (they will be logged again).
class CsvLog {
 public:
  CsvLog(const fs::path& path, bool resume, int64_t resume_step) : path_(path) {
    if (resume && fs::exists(path)) {
      std::istringstream in(read_text_file(path.string()));
      std::string line, kept;
      for (int n = 1; std::getline(in, line); ++n) {
        if (n == 1 || row_step(path, n, line) <= resume_step) kept += line + "\n";
      }
      write_text_file_atomic(path.string(), kept);  // nothing is cut before every row has been read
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

// Episode ends as bytes, to gather them from every rank: per end the return
// (double), length (int32), success and collision flags, the level's length
// and name.
std::string encode_ends(const std::vector<EpisodeEnd>& ends) {
  std::string out;
  for (const EpisodeEnd& e : ends) {
    const int32_t len = e.length, name = static_cast<int32_t>(e.level.size());
    const char flags[2] = {static_cast<char>(e.success), static_cast<char>(e.collision)};
    out.append(reinterpret_cast<const char*>(&e.episode_return), sizeof(double));
    out.append(reinterpret_cast<const char*>(&len), sizeof(len));
    out.append(flags, 2);
    out.append(reinterpret_cast<const char*>(&name), sizeof(name));
    out.append(e.level);
  }
  return out;
}

std::vector<EpisodeEnd> decode_ends(const std::vector<std::string>& parts) {
  std::vector<EpisodeEnd> ends;
  for (const std::string& p : parts) {
    size_t at = 0;
    while (at < p.size()) {
      EpisodeEnd e;
      int32_t len = 0, name = 0;
      std::memcpy(&e.episode_return, p.data() + at, sizeof(double));
      std::memcpy(&len, p.data() + at + 8, sizeof(len));
      e.length = len;
      e.success = p[at + 12] != 0;
      e.collision = p[at + 13] != 0;
      std::memcpy(&name, p.data() + at + 14, sizeof(name));
      e.level = p.substr(at + 18, static_cast<size_t>(name));
      at += 18 + static_cast<size_t>(name);
      ends.push_back(std::move(e));
    }
  }
  return ends;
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
  std::string text, file;
  int64_t total_steps = 0;
  read_state_fields(state_file(run_dir), [&] {
    text = state.at("config_yaml").get<std::string>();
    file = state.at("config_file").get<std::string>();
    total_steps = integer_at<int64_t>(state, "total_steps", state_file(run_dir));
  });
  if (config_text != nullptr) *config_text = text;
  TrainConfig cfg = parse_train_config(text, file);
  cfg.total_steps = total_steps;
  return cfg;
}

TrainResult train(TrainConfig cfg, const TrainOptions& opt) {
  using clock = std::chrono::steady_clock;
  Communicator& comm = opt.comm != nullptr ? *opt.comm : single_process();
  const bool root = comm.root();
  const int ranks = comm.size();
  std::ostream* con = root ? opt.console : nullptr;
  const fs::path run = opt.out_dir;
  // 1. The run folder: new, replaced, or resumed from its checkpoint. Rank 0
  // prepares it; an input error there is every rank's error.
  Checkpoint resume_from;
  Json resume_state;
  std::string folder_error;
  if (root) {
    try {
      if (opt.resume) {
        resume_from = load_checkpoint(run);
        resume_state = Json::parse(resume_from.state_json);
        const int saved_ranks = resume_state.value("ranks", 1);
        if (saved_ranks != ranks) {
          throw InputError((checkpoint_dir(run) / "state.json").string() + ": written by " + std::to_string(saved_ranks) +
                           " rank(s); resume it with as many (started with " + std::to_string(ranks) + ")");
        }
      } else {
        if (fs::exists(run) && !opt.overwrite) {
          throw InputError(run.string() + ": already exists; choose another --out, pass --overwrite, or --resume it");
        }
        fs::remove_all(run);
        fs::create_directories(run);
        std::ofstream(run / "config.yaml") << opt.config_text;
      }
    } catch (const InputError& e) {
      folder_error = e.what();
    }
  }
  comm.broadcast(&folder_error, 0);
  if (!folder_error.empty()) throw SharedInputError(folder_error);
  if (opt.resume && !root) {
    // The other ranks' own state (a shared file system holds the run folder).
    resume_from = load_rank_checkpoint(run, comm.rank());
    resume_state = Json::parse(load_checkpoint(run).state_json);
    const Json mine = Json::parse(resume_from.state_json);
    resume_state["agent"] = mine.at("agent");
    resume_state["env_rng"] = mine.at("env_rng");
  }
  if (opt.total_steps_override > 0) cfg.total_steps = opt.total_steps_override;

  // 2. Environments, curriculum and agent. Rank r > 0 draws its scenarios and
  // its action noise from streams of (seed, rank); rank 0 from the seed, as
  // one process does.
  auto curriculum = make_curriculum(cfg);
  const uint64_t seed = rank_seed(cfg.seed, comm.rank());
  auto vec = std::make_unique<VecEnv>(cfg.env, curriculum, cfg.envs, seed, cfg.threads);
  ParkingBatchEnv env(std::move(vec));
  auto agent = make_agent(cfg, env.observation_size(), env.action_size());
  agent->set_communicator(&comm);
  if (!root) agent->reseed_local(Rng::stream(seed, 0xa9e7ULL).next_u64());
  int64_t steps = 0;
  int64_t episodes_total = 0;
  if (opt.resume) {
    const std::string file = state_file(run);
    std::string agent_state, curriculum_state;
    read_state_fields(file, [&] {
      agent_state = resume_state.at("agent").dump();
      curriculum_state = resume_state.at("curriculum").dump();
      steps = integer_at<int64_t>(resume_state, "step", file);
      episodes_total = integer_at<int64_t>(resume_state, "episodes", file);
      if (!resume_state.at("env_rng").is_array()) throw_input_error(file, 0, "env_rng must be a list");
    });
    agent->restore(resume_from.tensors, agent_state, weights_file(run), file);
    std::vector<uint64_t> rng;
    for (const Json& w : resume_state.at("env_rng")) {
      const std::string text = w.is_string() ? w.get<std::string>() : w.dump();
      uint64_t v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (!w.is_string() || ec != std::errc() || end != text.data() + text.size()) {
        throw_input_error(file, 0,
                          "env_rng: expected unsigned 64-bit numbers as strings, found " + w.dump());
      }
      rng.push_back(v);
    }
    if (rng.size() != static_cast<size_t>(4 * cfg.envs)) throw_input_error(file, 0, "env RNG state does not match the env count");
    env.set_rng_state(rng);
    curriculum->set_state_json(curriculum_state, file);
  }
  if (!opt.resume && cfg.imitation.enabled()) {
    // Every rank computes the same warm start (same seed, same data).
    const std::vector<ImitationRound> rounds = imitate(cfg, curriculum, *agent->ppo(), cfg.seed, con);
    if (root) write_imitation_log((run / "imitation.csv").string(), rounds);
  }
  agent->broadcast_weights(comm);  // identical weights on every rank from the start
  env.reset();
  // Logs: rank 0 only.
  std::unique_ptr<CsvLog> csv;
  std::unique_ptr<TensorBoardWriter> tb;
  std::ofstream lessons_log;
  if (root) {
    csv = std::make_unique<CsvLog>(run / "progress.csv", opt.resume, steps);
    tb = opt.resume ? std::make_unique<TensorBoardWriter>(run.string(), steps) : std::make_unique<TensorBoardWriter>(run.string());
    lessons_log.open(run / "curriculum.log", std::ios::app);
  }

  auto agent_state = [&] {
    Json state;
    state["agent"] = Json::parse(agent->state_json());
    state["env_rng"] = rng_strings(env.rng_state());
    return state;
  };
  auto save = [&] {
    // Every rank's own part goes to rank 0, which writes the checkpoint.
    std::string mine;
    if (!root) mine = safetensors_bytes(agent->tensors()) + std::string(1, '\0') + agent_state().dump();
    const std::vector<std::string> parts = ranks > 1 ? comm.gather(mine, 0) : std::vector<std::string>{};
    if (root) {
      Json state = agent_state();
      state["format"] = "parkrl.checkpoint.v1";
      state["algo"] = to_string(cfg.algo);
      state["step"] = steps;
      state["total_steps"] = cfg.total_steps;
      state["episodes"] = episodes_total;
      state["config_file"] = fs::absolute(cfg.file).string();
      state["config_yaml"] = opt.config_text;
      state["observation_size"] = env.observation_size();
      state["action_size"] = env.action_size();
      state["curriculum"] = Json::parse(curriculum->state_json());
      state["lesson"] = curriculum->lesson_name(curriculum->lesson());
      std::vector<RankCheckpoint> others;
      for (size_t r = 1; r < parts.size(); ++r) {
        const size_t cut = parts[r].rfind('\0');
        others.push_back({parts[r].substr(0, cut), parts[r].substr(cut + 1)});
      }
      save_checkpoint(run, agent->tensors(), state.dump(), others);
    }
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
    steps += ranks * agent->iterate(env, steps, progress, &eps, &agent_log);
    // Every rank's finished episodes, in rank order, on every rank.
    if (ranks > 1) eps.ends = decode_ends(comm.all_gather(encode_ends(eps.ends)));
    episodes_total += static_cast<int64_t>(eps.ends.size());
    for (const EpisodeEnd& e : eps.ends) {
      window.push_back(e);
      if (static_cast<int>(window.size()) > cfg.stats_window_episodes) window.pop_front();
    }
    // The curriculum decides on rank 0 and the others take its state.
    std::string change = root ? curriculum->observe(eps.ends, progress) : "";
    if (ranks > 1) {
      std::string cstate = root ? curriculum->state_json() : "";
      comm.broadcast(&cstate, 0);
      if (!root) curriculum->set_state_json(cstate, "rank 0's curriculum");
    }
    if (!change.empty()) {
      const std::string line = "step " + std::to_string(steps) + ": " + change;
      lessons_log << line << "\n" << std::flush;
      if (con) *con << "curriculum: " << line << "\n";
    }
    // Divergence: stop before anything non-finite reaches a checkpoint (all
    // ranks together, whichever saw it).
    std::string bad;
    for (const auto& [key, value] : agent_log) {
      if (!std::isfinite(value) && bad.empty()) bad = key + " is not finite";
    }
    if (bad.empty() && !agent->finite()) bad = "a parameter is not finite";
    // One max-allreduce: the divergence and stop flags, and the weights'
    // checksum with its negation (max and min over the ranks must agree).
    const double checksum = ranks > 1 ? agent->weights_checksum() : 0.0;
    double flags[4] = {bad.empty() ? 0.0 : 1.0, (opt.stop != nullptr && opt.stop->load()) ? 1.0 : 0.0, checksum, -checksum};
    if (ranks > 1) {
      comm.max(flags, 4);
      if (flags[2] != -flags[3]) {
        throw std::runtime_error("step " + std::to_string(steps) + ": the ranks' weights differ (checksums " +
                                 std::to_string(-flags[3]) + " - " + std::to_string(flags[2]) + ")");
      }
    }
    if (flags[0] != 0.0) {
      throw std::runtime_error("step " + std::to_string(steps) + ": " + (bad.empty() ? "another rank's values are not finite" : bad) +
                               "; training stopped, the last good checkpoint is kept in " + checkpoint_dir(run).string());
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
    const bool stop = flags[1] != 0.0 ||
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
      if (root) {
        csv->write(row);
        for (const auto& [key, value] : row) {
          if (key != "step") tb->scalar(key, value, steps);
        }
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
