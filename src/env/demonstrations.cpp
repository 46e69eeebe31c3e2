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
    driver_.act(env, nullptr, action);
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

// A teacher's labelled driving: every decision the teacher labels is
// appended to `obs_out` and `act_out` with the teacher's action (clipped to
// the bounds); the teacher drives, unless there is a learner, which then
// drives but where a draw below `beta` hands the decision to the teacher.
class LabelledDriving : public Controller {
 public:
  LabelledDriving(Expert& teacher, const LearnerAct* learner, double beta, Rng* rng, std::vector<float>* obs_out,
                  std::vector<float>* act_out)
      : teacher_(teacher), learner_(learner), beta_(beta), rng_(rng), obs_out_(obs_out), act_out_(act_out) {}
  void reset(const ParkingEnv& env) override {
    teacher_.begin(env);
    label_.assign(env.spec().action_size, 0.0f);
  }
  void act(const ParkingEnv& env, const float* observation, float* action) override {
    const EnvSpec& spec = env.spec();
    const bool labelled = teacher_.act(env, label_.data());
    for (int a = 0; a < spec.action_size; ++a) label_[a] = std::clamp(label_[a], spec.action_low[a], spec.action_high[a]);
    if (labelled) {
      obs_out_->insert(obs_out_->end(), observation, observation + spec.observation_size);
      act_out_->insert(act_out_->end(), label_.begin(), label_.end());
    }
    if (learner_ == nullptr || rng_->uniform(0.0, 1.0) < beta_) {
      teacher_.drive(env, label_.data(), action);
    } else {
      (*learner_)(observation, action);
    }
  }

 private:
  Expert& teacher_;
  const LearnerAct* learner_;
  double beta_;
  Rng* rng_;
  std::vector<float>* obs_out_;
  std::vector<float>* act_out_;
  std::vector<float> label_;
};

// One labelled episode from a reset of `env`; returns whether it ended parked.
bool labelled_episode(ParkingEnv& env, Expert& teacher, const LearnerAct* learner, double beta, Rng* rng,
                      std::vector<float>* obs_out, std::vector<float>* act_out) {
  std::vector<float> obs(env.spec().observation_size);
  env.reset(obs.data());
  LabelledDriving driving(teacher, learner, beta, rng, obs_out, act_out);
  return rollout(env, driving, obs.data()).info.parked;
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
