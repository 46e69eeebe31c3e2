#include "trainer/trainer.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <deque>

#include "core/error.h"
#include "core/json_text.h"
#include "core/rng.h"
#include "scenario/spec_yaml.h"
#include "trainer/agent.h"
#include "trainer/curriculum.h"
#include "trainer/imitation.h"
#include "trainer/io/checkpoint.h"
#include "trainer/parking_batch_env.h"
#include "trainer/rl/communicator.h"
#include "trainer/rl/rank_payload.h"

#include "progress_reporter.h"
#include "run_state.h"

namespace parkrl {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::shared_ptr<Curriculum> make_curriculum(const TrainConfig& cfg) {
  CurriculumSpec spec = cfg.curriculum_file.empty() ? single_lesson(load_scenario_spec(cfg.scenario_file))
                                                    : load_curriculum(cfg.curriculum_file);
  return std::make_shared<Curriculum>(std::move(spec), cfg.seed);
}

// The last stats_window_episodes episodes, for the logged means.
class EpisodeWindow {
 public:
  explicit EpisodeWindow(int size) : size_(size) {}
  void add(const std::vector<EpisodeEnd>& ends) {
    for (const EpisodeEnd& e : ends) {
      window_.push_back(e);
      if (static_cast<int>(window_.size()) > size_) window_.pop_front();
    }
  }
  struct Means {
    double return_mean = 0.0, success_rate = 0.0, collision_rate = 0.0, length_mean = 0.0;
  };
  Means means() const {
    Means m;
    for (const EpisodeEnd& e : window_) {
      m.return_mean += e.episode_return;
      m.success_rate += e.success;
      m.collision_rate += e.collision;
      m.length_mean += e.length;
    }
    const double w = std::max<size_t>(1, window_.size());
    m.return_mean /= w;
    m.success_rate /= w;
    m.collision_rate /= w;
    m.length_mean /= w;
    return m;
  }

 private:
  int size_;
  std::deque<EpisodeEnd> window_;
};

// A progress.csv row: the loop's counters and rates, the episode window's
// means, the agent's losses, and each level's recent success rate (the
// sampled mode decides on these).
LogRow progress_row(int64_t steps, double wall_s, double rate, int64_t episodes, const EpisodeWindow::Means& means,
                    const LogRow& agent_log, const Curriculum& curriculum) {
  LogRow row{{"step", static_cast<double>(steps)},
             {"wall_s", wall_s},
             {"steps_per_s", rate},
             {"episodes", static_cast<double>(episodes)},
             {"return_mean", means.return_mean},
             {"success_rate", means.success_rate},
             {"collision_rate", means.collision_rate},
             {"length_mean", means.length_mean},
             {"lesson", static_cast<double>(curriculum.lesson())}};
  row.insert(row.end(), agent_log.begin(), agent_log.end());
  if (curriculum.levels() > 1) {
    const std::vector<double> levels = curriculum.level_success();
    for (int i = 0; i < curriculum.levels(); ++i) row.push_back({"success_" + curriculum.lesson_name(i), levels[i]});
  }
  return row;
}

// The curriculum decides on rank 0 and the others take its state; returns
// rank 0's change ("" when none).
std::string observe_curriculum(Curriculum& curriculum, const std::vector<EpisodeEnd>& ends, double progress,
                               Communicator& comm) {
  std::string change = comm.root() ? curriculum.observe(ends, progress) : "";
  if (comm.size() > 1) {
    std::string state = comm.root() ? curriculum.state_json() : "";
    comm.broadcast(&state, 0);
    if (!comm.root()) curriculum.set_state_json(state, "rank 0's curriculum");
  }
  return change;
}

// Divergence, stop requests and the ranks' agreement, in one
// max-allreduce: the divergence and stop flags, and the weights' checksum
// with its negation (max and min over the ranks must agree). Stops before
// anything non-finite reaches a checkpoint, on all ranks together,
// whichever saw it. Returns whether any rank asked to stop.
bool check_ranks(Communicator& comm, Agent& agent, const LogRow& agent_log, bool stop_requested, int64_t steps,
                 const fs::path& run) {
  std::string bad;
  for (const auto& [key, value] : agent_log) {
    if (!std::isfinite(value) && bad.empty()) bad = key + " is not finite";
  }
  if (bad.empty() && !agent.finite()) bad = "a parameter is not finite";
  const double checksum = comm.size() > 1 ? agent.weights_checksum() : 0.0;
  double flags[4] = {bad.empty() ? 0.0 : 1.0, stop_requested ? 1.0 : 0.0, checksum, -checksum};
  if (comm.size() > 1) {
    comm.max(flags, 4);
    if (flags[2] != -flags[3]) {
      throw std::runtime_error("step " + std::to_string(steps) + ": the ranks' weights differ (checksums " +
                               std::to_string(-flags[3]) + " - " + std::to_string(flags[2]) + ")");
    }
  }
  if (flags[0] != 0.0) {
    throw std::runtime_error("step " + std::to_string(steps) + ": " +
                             (bad.empty() ? "another rank's values are not finite" : bad) +
                             "; training stopped, the last good checkpoint is kept in " + checkpoint_dir(run).string());
  }
  return flags[1] != 0.0;
}

// What a run trains: its curriculum, its environments, its agent and the
// counters it resumes from.
struct TrainingSession {
  std::shared_ptr<Curriculum> curriculum;
  std::unique_ptr<ParkingBatchEnv> env;
  std::unique_ptr<Agent> agent;
  RunCounters counters;
};

// Environments, curriculum and agent, warm-started, resumed or imitated.
// Rank r > 0 draws its scenarios and its action noise from streams of
// (seed, rank); rank 0 from the seed, as one process does.
TrainingSession start_session(const TrainConfig& cfg, const TrainOptions& opt, Communicator& comm, const Checkpoint& warm,
                              const ResumePoint& resume_from) {
  const fs::path run = opt.out_dir;
  const bool root = comm.root();
  TrainingSession s;
  s.curriculum = make_curriculum(cfg);
  const uint64_t seed = rank_seed(cfg.seed, comm.rank());
  s.env = make_training_env(cfg.env, s.curriculum, cfg.envs, seed, cfg.threads);
  s.agent = make_agent(cfg, s.env->observation_size(), s.env->action_size());
  s.agent->set_communicator(&comm);
  if (!warm.state_json.empty()) {
    apply_warm_start(warm, cfg.init_from, driven_vehicle(cfg.env, s.curriculum->vehicle_preset()), cfg.env,
                     s.env->observation_size(), *s.agent);
    if (!std::isnan(cfg.init_from_log_std) && s.agent->ppo()) s.agent->ppo()->set_log_std(cfg.init_from_log_std);
  }
  // After the warm start, whose RNG state is rank 0's.
  if (!root) s.agent->reseed_local(Rng::stream(seed, 0xa9e7ULL).next_u64());
  if (opt.resume) s.counters = restore_run(resume_from, run, cfg.envs, *s.agent, *s.env, *s.curriculum);
  if (!opt.resume && cfg.imitation.enabled()) {
    // Every rank computes the same warm start (same seed, same data).
    const std::vector<ImitationRound> rounds =
        imitate(cfg, s.curriculum, *s.agent->ppo(), cfg.seed, root ? opt.console : nullptr);
    if (root) write_imitation_log((run / "imitation.csv").string(), rounds);
  }
  s.agent->broadcast_weights(comm);  // identical weights on every rank from the start
  s.env->reset();
  return s;
}

// A checkpoint, then fresh episodes: a resumed run continues exactly.
void save_and_restart_episodes(const TrainConfig& cfg, const TrainOptions& opt, Communicator& comm, TrainingSession& s) {
  save_run_checkpoint(opt.out_dir, cfg, opt.config_text, s.counters, *s.agent, *s.env, *s.curriculum, comm);
  s.env->reset();
  s.agent->on_env_reset();
}

// Collect and learn, feed the curriculum, check the ranks, log, checkpoint;
// until the steps are done or a stop is asked for.
TrainResult train_loop(const TrainConfig& cfg, const TrainOptions& opt, Communicator& comm, TrainingSession& s,
                       ProgressReporter& report) {
  using clock = std::chrono::steady_clock;
  const int ranks = comm.size();
  RunCounters& counters = s.counters;
  Curriculum& curriculum = *s.curriculum;
  TrainResult result;
  EpisodeWindow window(cfg.stats_window_episodes);
  const auto t0 = clock::now();
  const int64_t start_steps = counters.steps;
  int64_t next_log = (counters.steps / cfg.log_every_steps + 1) * cfg.log_every_steps;
  int64_t next_checkpoint = (counters.steps / cfg.checkpoint_every_steps + 1) * cfg.checkpoint_every_steps;
  LogRow agent_log;
  while (counters.steps < cfg.total_steps) {
    const double progress = static_cast<double>(counters.steps) / cfg.total_steps;
    EpisodeStats eps;
    counters.steps += ranks * s.agent->iterate(*s.env, counters.steps, progress, &eps, &agent_log);
    // Every rank's finished episodes, in rank order, on every rank.
    if (ranks > 1) eps.ends = decode_episode_ends(comm.all_gather(encode_episode_ends(eps.ends)));
    counters.episodes += static_cast<int64_t>(eps.ends.size());
    window.add(eps.ends);
    const std::string change = observe_curriculum(curriculum, eps.ends, progress, comm);
    if (!change.empty()) report.curriculum_change(counters.steps, change);
    const bool stop_requested =
        check_ranks(comm, *s.agent, agent_log, opt.stop != nullptr && opt.stop->load(), counters.steps, opt.out_dir);
    const int64_t steps = counters.steps;
    const EpisodeWindow::Means means = window.means();
    result.return_mean = means.return_mean;
    result.success_rate = means.success_rate;
    result.collision_rate = means.collision_rate;
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    const double rate = (steps - start_steps) / std::max(wall, 1e-9);
    const bool stop =
        stop_requested || (opt.stop_after_steps > 0 && steps >= opt.stop_after_steps && steps < cfg.total_steps);
    if (steps >= next_log || steps >= cfg.total_steps || stop) {
      next_log += cfg.log_every_steps;
      report.row(progress_row(steps, wall, rate, counters.episodes, means, agent_log, curriculum), steps);
      report.line({steps, cfg.total_steps, rate, means.return_mean, means.success_rate, means.collision_rate,
                   curriculum.lesson_name(curriculum.lesson())});
    }
    if (steps >= next_checkpoint || steps >= cfg.total_steps || stop) {
      next_checkpoint += cfg.checkpoint_every_steps;
      save_and_restart_episodes(cfg, opt, comm, s);
    }
    if (stop) {
      result.interrupted = true;
      break;
    }
  }
  result.steps = counters.steps;
  result.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  result.steps_per_s = (counters.steps - start_steps) / std::max(result.wall_s, 1e-9);
  result.episodes = counters.episodes;
  result.lesson = curriculum.lesson_name(curriculum.lesson());
  return result;
}

}  // namespace

TrainConfig checkpoint_config(const fs::path& run_dir, std::string* config_text) {
  return checkpoint_config(load_checkpoint(run_dir).state_json, run_dir, config_text);
}

TrainConfig checkpoint_config(const std::string& state_json, const fs::path& run_dir, std::string* config_text) {
  const Json state = Json::parse(state_json);
  const std::string where = state_file(run_dir);
  std::string text, file, format, algo;
  int64_t total_steps = 0;
  read_state_fields(where, [&] {
    format = state.at("format").get<std::string>();
    algo = state.at("algo").get<std::string>();
    text = state.at("config_yaml").get<std::string>();
    file = state.at("config_file").get<std::string>();
    total_steps = integer_at<int64_t>(state, "total_steps", where);
  });
  if (format != kCheckpointFormat) {
    throw_input_error(where, 0, "format '" + format + "' is not " + kCheckpointFormat + ", the one this parkrl reads");
  }
  if (config_text != nullptr) *config_text = text;
  if (!file.empty()) file = (fs::absolute(run_dir) / file).lexically_normal().string();  // state.json keeps it relative
  // The embedded run file is parsed as the file it came from (its relative
  // paths resolve there), but its errors are state.json's: that is the text.
  TrainConfig cfg;
  try {
    cfg = parse_train_config(text, file);
  } catch (const InputError& e) {
    throw_input_error(where, 0, "config_yaml: " + unlocated(e.what(), file));
  }
  if (algo != to_string(cfg.algo)) {
    throw_input_error(where, 0, "algo '" + algo + "' differs from its config_yaml's '" + to_string(cfg.algo) + "'");
  }
  cfg.total_steps = total_steps;
  return cfg;
}

TrainResult train(TrainConfig cfg, const TrainOptions& opt) {
  Communicator& comm = opt.comm != nullptr ? *opt.comm : single_process();
  const fs::path run = opt.out_dir;
  // 1. The warm start, checked before anything is written; the run folder:
  // new, replaced, or resumed from its checkpoint.
  const Checkpoint warm = !opt.resume && !cfg.init_from.empty() ? load_warm_start(cfg) : Checkpoint{};
  NewRunFolder fresh;
  const ResumePoint resume_from = prepare_run_folder(run, opt, comm, &fresh);
  if (opt.total_steps_override > 0) cfg.total_steps = opt.total_steps_override;
  // 2. What it trains.
  TrainingSession session = start_session(cfg, opt, comm, warm, resume_from);
  ProgressReporter report(comm.root(), run, opt.resume, session.counters.steps, opt.console);
  // A new run has a loadable checkpoint from the start (the initial
  // weights), so that a divergence always leaves one behind.
  if (!opt.resume) save_and_restart_episodes(cfg, opt, comm, session);
  fresh.keep();
  // 3. The loop.
  return train_loop(cfg, opt, comm, session, report);
}

}  // namespace parkrl
