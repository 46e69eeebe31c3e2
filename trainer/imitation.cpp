#include "trainer/imitation.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "core/text_file.h"
#include "env/demonstrations.h"
#include "env/parking_env.h"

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
constexpr const char* kImitationLogHeader = "round,episodes,parked,decisions,mse,wall_s";

}  // namespace

std::vector<ImitationRound> imitate(const TrainConfig& cfg, std::shared_ptr<const Curriculum> curriculum, Ppo& ppo,
                                    uint64_t seed, std::ostream* console, const AfterImitationRound& after_round) {
  using clock = std::chrono::steady_clock;
  const ImitationConfig& ic = cfg.imitation;
  std::vector<ImitationRound> rounds;
  if (!ic.enabled()) return rounds;
  ParkingEnv env(cfg.env, std::make_shared<AllLevelsSampler>(std::move(curriculum)), seed, kImitationEnvId);
  PlannerDriverConfig planner;
  planner.max_replans = 20;  // DAgger: the planner driver labels states far off its first plan
  std::unique_ptr<Expert> expert = make_expert(env, planner);
  auto say = [&](const ImitationRound& r) {
    if (console == nullptr) return;
    char line[200];
    std::snprintf(line, sizeof line, "imitation: %-9s %4d episodes, %4d parked, %7d decisions, mse %.4f, %.0f s\n",
                  r.round == 0 ? "cloning" : ("DAgger " + std::to_string(r.round)).c_str(), r.episodes, r.parked,
                  r.decisions, r.mse, r.wall_s);
    *console << line << std::flush;
  };

  auto t0 = clock::now();
  Demonstrations data;
  collect_demonstrations(env, *expert, ic.demo_episodes, &data);
  ImitationRound bc;
  bc.episodes = data.episodes;
  bc.parked = data.kept;
  bc.decisions = data.rows();
  bc.mse = ppo.behaviour_clone(data.observations.data(), data.actions.data(), data.rows(), ic.epochs, ic.learning_rate);
  bc.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  rounds.push_back(bc);
  say(bc);
  if (after_round) after_round(bc, ppo);

  Rng mix(seed ^ kDaggerMixSalt);
  const LearnerAct learner = [&](const float* o, float* a) { ppo.act_deterministic(o, 1, a); };
  for (int round = 1; round <= ic.dagger_rounds; ++round) {
    t0 = clock::now();
    ImitationRound r;
    r.round = round;
    r.episodes = ic.dagger_episodes;
    r.parked = collect_dagger_labels(env, *expert, learner, ic.dagger_episodes, round == 1 ? ic.first_round_beta : 0.0,
                                     mix, &data);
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
