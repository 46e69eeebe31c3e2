// Demonstrations: what an expert observes and does in a ParkingEnv, step by
// step, for behaviour cloning and DAgger. Two experts: the planner driver
// (plans its own path at each reset) and, for the `guided` observation, the
// env's route guide (the tracker on the very route the learner is shown).
// Plain data; not thread-safe.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

#include "core/rng.h"

#include "env/controller.h"
#include "env/parking_env.h"
#include "env/planner_driver.h"

namespace parkrl {

struct Demonstrations {
  int observation_size = 0;
  int action_size = 0;
  std::vector<float> observations;  // row-major, one row a decision
  std::vector<float> actions;       // the expert's, clipped to the action bounds
  int episodes = 0;                 // driven
  int kept = 0;                     // in the data
  int rows() const { return observation_size ? static_cast<int>(observations.size()) / observation_size : 0; }
};

// The teacher of a labelled episode.
class Expert {
 public:
  virtual ~Expert() = default;
  // After each reset of `env`.
  virtual void begin(const ParkingEnv& env) = 0;
  // The expert's action for the env's current state. True when it is a
  // label for the learner; false when the expert only drives (a decision
  // between the replan teacher's fresh plans, or one it found no path for).
  virtual bool act(const ParkingEnv& env, float* action) = 0;
  // The action when the expert drives (demonstrations, DAgger's mixed
  // decisions), after act() on the same state: by default the label itself.
  virtual void drive(const ParkingEnv& env, const float* label, float* action) {
    std::copy(label, label + env.spec().action_size, action);
  }
};

// The env's route guide when it has one (observation `guided`), else a
// planner driver with `planner`.
std::unique_ptr<Expert> make_expert(const ParkingEnv& env, const PlannerDriverConfig& planner = planner_driver_config());

// Drives `episodes` resets of `env` with `expert`, appending the parked ones to `out`.
void collect_demonstrations(ParkingEnv& env, Expert& expert, int episodes, Demonstrations* out);

// A learner's action for an observation (the policy being cloned).
using LearnerAct = ObservationPolicyFn;

// DAgger (Ross, Gordon and Bagnell 2011): `episodes` resets driven by the
// learner, or by the expert with probability `beta` per decision; every
// visited state is labelled with the expert's action there (both experts
// replan when the car is off their path) and appended to `out`, whatever
// the outcome. Returns how many episodes ended parked.
int collect_dagger_labels(ParkingEnv& env, Expert& expert, const LearnerAct& learner, int episodes, double beta,
                          Rng& rng, Demonstrations* out);

}  // namespace parkrl
