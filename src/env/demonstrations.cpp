#include "env/demonstrations.h"

#include <algorithm>

#include "core/error.h"

namespace parkrl {

namespace {

class PlannerExpert : public Expert {
 public:
  explicit PlannerExpert(const PlannerDriverConfig& config) : driver_(config) {}
  void begin(const ParkingEnv& env) override { driver_.plan(env); }
  bool act(const ParkingEnv& env, float* action) override {
    driver_.act(env, action);
    return true;
  }

 private:
  PlannerDriver driver_;
};

// The env plans and tracks its route itself; the expert only reads it.
class GuideExpert : public Expert {
 public:
  void begin(const ParkingEnv&) override {}
  bool act(const ParkingEnv& env, float* action) override { return env.expert_action(action); }
};

// One episode from a reset of `env`: every decision the teacher labels is
// appended to `obs_out` and `act_out` with the teacher's action (clipped to
// the bounds); the teacher drives, unless there is a learner, which then
// drives but where a draw below `beta` hands the decision to the teacher.
// Returns whether the episode ended parked.
bool labelled_episode(ParkingEnv& env, Expert& teacher, const LearnerAct* learner, double beta, Rng* rng,
                      std::vector<float>* obs_out, std::vector<float>* act_out) {
  const EnvSpec& spec = env.spec();
  std::vector<float> obs(spec.observation_size), label(spec.action_size), action(spec.action_size);
  env.reset(obs.data());
  teacher.begin(env);
  StepResult r;
  while (!r.terminated && !r.truncated) {
    const bool labelled = teacher.act(env, label.data());
    for (int a = 0; a < spec.action_size; ++a) label[a] = std::clamp(label[a], spec.action_low[a], spec.action_high[a]);
    if (labelled) {
      obs_out->insert(obs_out->end(), obs.begin(), obs.end());
      act_out->insert(act_out->end(), label.begin(), label.end());
    }
    if (learner == nullptr || rng->uniform(0.0, 1.0) < beta) {
      teacher.drive(env, label.data(), action.data());
    } else {
      (*learner)(obs.data(), action.data());
    }
    r = env.step(action.data(), obs.data());
  }
  return r.info.parked;
}

}  // namespace

std::unique_ptr<Expert> make_expert(const ParkingEnv& env, const PlannerDriverConfig& planner) {
  if (env.config().control != ControlMode::kFull) {
    throw InputError("imitation: the experts drive the full control mode (steering and signed speed), not '" +
                     std::string(to_string(env.config().control)) + "'");
  }
  if (env.guide() != nullptr) return std::make_unique<GuideExpert>();
  return std::make_unique<PlannerExpert>(planner);
}

void collect_demonstrations(ParkingEnv& env, Expert& expert, int episodes, Demonstrations* out) {
  out->observation_size = env.spec().observation_size;
  out->action_size = env.spec().action_size;
  std::vector<float> ep_obs, ep_act;
  for (int e = 0; e < episodes; ++e) {
    ep_obs.clear();
    ep_act.clear();
    const bool parked = labelled_episode(env, expert, nullptr, 1.0, nullptr, &ep_obs, &ep_act);
    ++out->episodes;
    if (!parked) continue;
    ++out->kept;
    out->observations.insert(out->observations.end(), ep_obs.begin(), ep_obs.end());
    out->actions.insert(out->actions.end(), ep_act.begin(), ep_act.end());
  }
}

int collect_dagger_labels(ParkingEnv& env, Expert& expert, const LearnerAct& learner, int episodes, double beta,
                          Rng& rng, Demonstrations* out) {
  out->observation_size = env.spec().observation_size;
  out->action_size = env.spec().action_size;
  int parked = 0;
  for (int e = 0; e < episodes; ++e) {
    parked += labelled_episode(env, expert, &learner, beta, &rng, &out->observations, &out->actions) ? 1 : 0;
    ++out->episodes;
    ++out->kept;
  }
  return parked;
}

}  // namespace parkrl
