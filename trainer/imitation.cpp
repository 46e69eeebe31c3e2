#include "trainer/imitation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "core/text_file.h"
#include "core/threads.h"
#include "env/demonstrations.h"
#include "env/parking_env.h"
#include "env/replan_teacher.h"

namespace parkrl {

namespace {

// Every level of the curriculum alike, the level drawn from the seed.
class AllLevelsSampler : public ScenarioSampler {
 public:
  explicit AllLevelsSampler(std::shared_ptr<const Curriculum> c) : curriculum_(std::move(c)) {}
  Scenario sample(uint64_t seed) const override {
    Rng pick(seed ^ 0x1e7e15ULL);
    return curriculum_->sample_level(static_cast<int>(pick.uniform_index(curriculum_->levels())), seed);
  }
  std::string vehicle_preset() const override { return curriculum_->vehicle_preset(); }
  std::string sensor_preset() const override { return curriculum_->sensor_preset(); }

 private:
  std::shared_ptr<const Curriculum> curriculum_;
};

// The env's streams for imitation: apart from training's (seed, env id) streams.
constexpr uint64_t kImitationEnvId = 0x1a17a7e;
constexpr uint64_t kDaggerMixSalt = 0xda99e4ULL;
constexpr uint64_t kLaneSalt = 0x9e3779b97f4a7c15ULL;
constexpr const char* kImitationLogHeader = "round,episodes,parked,decisions,mse,wall_s";

// One env of the collection, with its teacher and its DAgger draws.
struct Lane {
  std::unique_ptr<ParkingEnv> env;
  std::unique_ptr<Expert> expert;
  Rng mix;
  Demonstrations data;  // this lane's share of a round
  int parked = 0;
};

std::unique_ptr<Expert> make_teacher(const TrainConfig& cfg, const ParkingEnv& env) {
  if (cfg.imitation.teacher != ImitationTeacher::kAuto) {
    ReplanTeacherConfig t;
    t.planning = cfg.env.guide;
    t.replan_every = cfg.imitation.replan_every;
    t.at_standstill = cfg.imitation.teacher == ImitationTeacher::kStandstill;
    return std::make_unique<ReplanTeacher>(t);
  }
  PlannerDriverConfig planner = planner_driver_config();
  planner.max_replans = 20;  // DAgger: the planner driver labels states far off its first plan
  return make_expert(env, planner);
}

std::vector<Lane> make_lanes(const TrainConfig& cfg, std::shared_ptr<const Curriculum> curriculum, uint64_t seed) {
  auto sampler = std::make_shared<AllLevelsSampler>(std::move(curriculum));
  std::vector<Lane> lanes;
  for (int l = 0; l < cfg.imitation.lanes; ++l) {
    Lane lane{std::make_unique<ParkingEnv>(cfg.env, sampler, seed, kImitationEnvId + static_cast<uint64_t>(l)), nullptr,
              Rng(seed ^ kDaggerMixSalt ^ (kLaneSalt * static_cast<uint64_t>(l))), {}, 0};
    lane.expert = make_teacher(cfg, *lane.env);
    lanes.push_back(std::move(lane));
  }
  return lanes;
}

// `episodes` split over the lanes in fixed shares, collected in parallel
// (`collect(lane, share)` fills lane.data and lane.parked), then appended
// to `data` in lane order: the same bytes for any thread count.
template <typename Collect>
int collect_over_lanes(std::vector<Lane>& lanes, int episodes, int threads, Demonstrations* data, Collect collect) {
  const int n = static_cast<int>(lanes.size());
  std::vector<std::exception_ptr> failed(lanes.size());  // an exception must not leave an OpenMP region
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (n > 1)
  for (int l = 0; l < n; ++l) {
    const int share = episodes * (l + 1) / n - episodes * l / n;
    Lane& lane = lanes[static_cast<size_t>(l)];
    lane.data = Demonstrations{};
    lane.parked = 0;
    try {
      collect(lane, share);
    } catch (...) {
      failed[static_cast<size_t>(l)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed) {
    if (e) std::rethrow_exception(e);
  }
  int parked = 0;
  for (Lane& lane : lanes) {
    data->observation_size = lane.data.observation_size;
    data->action_size = lane.data.action_size;
    data->observations.insert(data->observations.end(), lane.data.observations.begin(), lane.data.observations.end());
    data->actions.insert(data->actions.end(), lane.data.actions.begin(), lane.data.actions.end());
    data->episodes += lane.data.episodes;
    data->kept += lane.data.kept;
    parked += lane.parked;
  }
  return parked;
}

}  // namespace

std::vector<ImitationRound> imitate(const TrainConfig& cfg, std::shared_ptr<const Curriculum> curriculum, Ppo& ppo,
                                    uint64_t seed, std::ostream* console, const AfterImitationRound& after_round) {
  using clock = std::chrono::steady_clock;
  const ImitationConfig& ic = cfg.imitation;
  std::vector<ImitationRound> rounds;
  if (!ic.enabled()) return rounds;
  std::vector<Lane> lanes = make_lanes(cfg, std::move(curriculum), seed);
  const int threads = resolve_threads(cfg.threads);
  auto say = [&](const ImitationRound& r) {
    if (console == nullptr) return;
    char line[240];
    std::snprintf(line, sizeof line, "imitation: %-9s %4d episodes, %4d parked, %7d decisions, mse %.4f, %.0f s",
                  r.round == 0 ? "cloning" : ("DAgger " + std::to_string(r.round)).c_str(), r.episodes, r.parked,
                  r.decisions, r.mse, r.wall_s);
    *console << line;
    if (ppo.gear_head()) {
      std::snprintf(line, sizeof line, ", gear cross-entropy %.3f, accuracy %.3f", ppo.last_gear_stats().cross_entropy,
                    ppo.last_gear_stats().accuracy);
      *console << line;
    }
    *console << '\n' << std::flush;
  };

  auto t0 = clock::now();
  Demonstrations data;
  collect_over_lanes(lanes, ic.demo_episodes, threads, &data, [](Lane& lane, int share) {
    collect_demonstrations(*lane.env, *lane.expert, share, &lane.data);
  });
  ImitationRound bc;
  bc.episodes = data.episodes;
  bc.parked = data.kept;
  bc.decisions = data.rows();
  bc.mse = ppo.behaviour_clone(data.observations.data(), data.actions.data(), data.rows(), ic.epochs, ic.learning_rate);
  bc.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  rounds.push_back(bc);
  say(bc);
  if (after_round) after_round(bc, ppo);

  // The policy's scratch buffers are shared: one forward pass at a time
  // (a pass is far cheaper than the teacher's plan it waits beside).
  const LearnerAct learner = [&](const float* o, float* a) {
#pragma omp critical(parkrl_imitation_learner)
    ppo.act_deterministic(o, 1, a);
  };
  for (int round = 1; round <= ic.dagger_rounds; ++round) {
    t0 = clock::now();
    ImitationRound r;
    r.round = round;
    r.episodes = ic.dagger_episodes;
    const double beta = round == 1 ? ic.first_round_beta : 0.0;
    r.parked = collect_over_lanes(lanes, ic.dagger_episodes, threads, &data, [&](Lane& lane, int share) {
      lane.parked = collect_dagger_labels(*lane.env, *lane.expert, learner, share, beta, lane.mix, &lane.data);
    });
    r.decisions = data.rows();
    r.mse = ppo.behaviour_clone(data.observations.data(), data.actions.data(), data.rows(), ic.dagger_epochs,
                                ic.learning_rate);
    r.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
    rounds.push_back(r);
    say(r);
    if (after_round) after_round(r, ppo);
  }
  // PPO explores from the cloned policy with a small noise.
  ppo.set_log_std(ic.log_std_after);
  return rounds;
}

void write_imitation_log(const std::string& file, const std::vector<ImitationRound>& rounds) {
  std::ostringstream out;
  out << kImitationLogHeader << '\n';
  for (const ImitationRound& r : rounds) {
    out << r.round << ',' << r.episodes << ',' << r.parked << ',' << r.decisions << ',' << r.mse << ',' << r.wall_s << '\n';
  }
  write_text_file_atomic(file, out.str());
}

std::vector<ImitationRound> read_imitation_log(const std::string& file) {
  std::istringstream in(read_text_file(file));
  std::string line;
  if (!std::getline(in, line) || line != kImitationLogHeader) {
    throw_input_error(file, 1, std::string("expected the header '") + kImitationLogHeader + "'");
  }
  std::vector<ImitationRound> rounds;
  for (int n = 2; std::getline(in, line); ++n) {
    ImitationRound r;
    char tail = 0;
    if (std::sscanf(line.c_str(), "%d,%d,%d,%d,%lf,%lf%c", &r.round, &r.episodes, &r.parked, &r.decisions, &r.mse,
                    &r.wall_s, &tail) != 6 ||
        !std::isfinite(r.mse) || !std::isfinite(r.wall_s) || r.wall_s < 0.0) {
      throw_input_error(file, n, "expected six values round,episodes,parked,decisions,mse,wall_s, found '" + line + "'");
    }
    rounds.push_back(r);
  }
  return rounds;
}

}  // namespace parkrl
