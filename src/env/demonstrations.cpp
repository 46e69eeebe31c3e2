#include "env/demonstrations.h"

#include <algorithm>

namespace parkrl {

void collect_planner_demonstrations(ParkingEnv& env, PlannerDriver& expert, int episodes, Demonstrations* out) {
  const EnvSpec& spec = env.spec();
  out->observation_size = spec.observation_size;
  out->action_size = spec.action_size;
  std::vector<float> obs(spec.observation_size), action(spec.action_size);
  std::vector<float> ep_obs, ep_act;
  for (int e = 0; e < episodes; ++e) {
    env.reset(obs.data());
    expert.plan(env);
    ep_obs.clear();
    ep_act.clear();
    StepResult r;
    while (!r.terminated && !r.truncated) {
      expert.act(env, action.data());
      for (int a = 0; a < spec.action_size; ++a) action[a] = std::clamp(action[a], spec.action_low[a], spec.action_high[a]);
      ep_obs.insert(ep_obs.end(), obs.begin(), obs.end());
      ep_act.insert(ep_act.end(), action.begin(), action.end());
      r = env.step(action.data(), obs.data());
    }
    ++out->episodes;
    if (!r.info.parked) continue;
    ++out->kept;
    out->observations.insert(out->observations.end(), ep_obs.begin(), ep_obs.end());
    out->actions.insert(out->actions.end(), ep_act.begin(), ep_act.end());
  }
}

int collect_dagger_labels(ParkingEnv& env, const PlannerDriverConfig& expert, const LearnerAct& learner, int episodes,
                          double beta, Rng& rng, Demonstrations* out) {
  const EnvSpec& spec = env.spec();
  out->observation_size = spec.observation_size;
  out->action_size = spec.action_size;
  std::vector<float> obs(spec.observation_size), label(spec.action_size), action(spec.action_size);
  int parked = 0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(obs.data());
    PlannerDriver teacher(expert);
    teacher.plan(env);
    StepResult r;
    while (!r.terminated && !r.truncated) {
      teacher.act(env, label.data());
      for (int a = 0; a < spec.action_size; ++a) label[a] = std::clamp(label[a], spec.action_low[a], spec.action_high[a]);
      out->observations.insert(out->observations.end(), obs.begin(), obs.end());
      out->actions.insert(out->actions.end(), label.begin(), label.end());
      if (rng.uniform(0.0, 1.0) < beta) {
        action = label;
      } else {
        learner(obs.data(), action.data());
      }
      r = env.step(action.data(), obs.data());
    }
    ++out->episodes;
    ++out->kept;
    parked += r.info.parked ? 1 : 0;
  }
  return parked;
}

}  // namespace parkrl
