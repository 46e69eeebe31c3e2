// Controller: whatever drives a ParkingEnv one decision at a time - the
// scripted driver, the planner driver, the route guide's tracker, the replan
// teacher, a trained policy, HOPE's shot assist around any of them - and the
// one rollout loop they all run in (drive, eval, bench clone, imitation).
// A controller is told of each new episode, then asked for an action at
// every decision; it may read the env (the car's pose, the scenario) but
// never steps it. Not thread-safe: one per env.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "env/parking_env.h"

namespace parkrl {

class Controller {
 public:
  virtual ~Controller() = default;
  // A new episode of `env`, after its reset.
  virtual void reset(const ParkingEnv& env) = 0;
  // The action for the env's current state; `observation` is the one the
  // env returned for it (action_size values out, within the action bounds).
  virtual void act(const ParkingEnv& env, const float* observation, float* action) = 0;

  // Controllers that plan report it: this episode's search time (replans
  // included) and a line that `parkrl drive` prints under the episode.
  virtual bool plans() const { return false; }
  virtual double planning_time_s() const { return 0.0; }
  virtual std::string planning_note() const { return {}; }
};

// A function of the observation alone as a controller: a trained policy's
// forward pass, the learner in DAgger.
using ObservationPolicyFn = std::function<void(const float* observation, float* action)>;
class ObservationPolicy : public Controller {
 public:
  explicit ObservationPolicy(ObservationPolicyFn policy) : policy_(std::move(policy)) {}
  void reset(const ParkingEnv&) override {}
  void act(const ParkingEnv&, const float* observation, float* action) override { policy_(observation, action); }

 private:
  ObservationPolicyFn policy_;
};

// Drives `env` from the state it was just reset to (its observation in
// `observation`, observation_size floats, overwritten as it steps) until the
// episode terminates or is truncated: controller.reset(env) first, then
// act and step. Returns the last step's result.
StepResult rollout(ParkingEnv& env, Controller& controller, float* observation);

}  // namespace parkrl
