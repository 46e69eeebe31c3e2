// Demonstrations: what an expert (the planner driver) observes and does in a
// ParkingEnv, step by step, for behaviour cloning. Only the episodes the
// expert finishes parked are kept. Plain data; not thread-safe.
#pragma once

#include <functional>
#include <vector>

#include "core/rng.h"

#include "env/parking_env.h"
#include "env/planner_driver.h"

namespace parkrl {

struct Demonstrations {
  int observation_size = 0;
  int action_size = 0;
  std::vector<float> observations;  // row-major, one row a decision
  std::vector<float> actions;       // the expert's, clipped to the action bounds
  int episodes = 0;                 // driven
  int kept = 0;                     // parked, and so in the data
  int rows() const { return observation_size ? static_cast<int>(observations.size()) / observation_size : 0; }
};

// Drives `episodes` resets of `env` with `expert`, appending the parked ones to `out`.
void collect_planner_demonstrations(ParkingEnv& env, PlannerDriver& expert, int episodes, Demonstrations* out);

// A learner's action for an observation (the policy being cloned).
using LearnerAct = std::function<void(const float* observation, float* action)>;

// DAgger (Ross, Gordon and Bagnell 2011): `episodes` resets driven by the
// learner, or by the expert with probability `beta` per decision; every
// visited state is labelled with the expert's action there (the planner
// driver, which replans when the car is off its path) and appended to `out`,
// whatever the outcome. Returns how many episodes ended parked.
int collect_dagger_labels(ParkingEnv& env, const PlannerDriverConfig& expert, const LearnerAct& learner, int episodes,
                          double beta, Rng& rng, Demonstrations* out);

}  // namespace parkrl
