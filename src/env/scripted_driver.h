// ScriptedDriver: drives forward into the target slot along a planned path
// (a Hermite curve to a pose before the slot, then straight in), steering by
// the Stanley law and braking to stop at the slot centre, through a ParkingEnv's own action
// space - the proof that the task is solvable with these dynamics, and a
// baseline to compare policies with. Forward (nose-in) parking only.
#pragma once

#include <vector>

#include "core/geometry.h"
#include "env/controller.h"
#include "env/parking_env.h"

namespace parkrl {

class ScriptedDriver : public Controller {
 public:
  // Plans the path of the env's current episode.
  void reset(const ParkingEnv& env) override;
  // The action for the env's current state (it reads the car's state, not the observation).
  void act(const ParkingEnv& env, const float* observation, float* action) override;
  // The planned path of the body centre: start -> pre-entry pose -> slot centre.
  const std::vector<Vec2>& path_m() const { return path_m_; }
  double max_path_curvature_per_m() const { return max_curvature_per_m_; }

 private:
  std::vector<Vec2> path_m_;  // dense, 5 cm apart, then 3 m past the slot centre
  int goal_index_ = 0;        // the slot centre's point
  int progress_index_ = 0;
  double steer_command_rad_ = 0.0;
  double max_curvature_per_m_ = 0.0;
  Vec2 goal_dir_ = Vec2::UnitX();
};

}  // namespace parkrl
