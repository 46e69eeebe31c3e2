#include <vector>

#include "env/controller.h"

namespace parkrl {

StepResult rollout(ParkingEnv& env, Controller& controller, float* observation) {
  std::vector<float> action(env.spec().action_size);
  controller.reset(env);
  StepResult r;
  while (!r.terminated && !r.truncated) {
    controller.act(env, observation, action.data());
    r = env.step(action.data(), observation);
  }
  return r;
}

}  // namespace parkrl
