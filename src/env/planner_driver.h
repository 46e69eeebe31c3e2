// PlannerDriver: the classical parker in the environment. At each reset it
// plans with Hybrid A* (plan/hybrid_astar.h) from the car's pose to the
// target, then drives the path through the env's own `full` action space
// with the PathTracker; when the tracking error passes the tracker's bound
// it plans again from where the car is (at most `max_replans` times). The
// baseline of the tiers table and the teacher of learned parkers. One driver
// per env; not thread-safe.
#pragma once

#include <memory>

#include "env/parking_env.h"
#include "env/route_guide.h"
#include "plan/hybrid_astar.h"
#include "plan/path_tracker.h"

namespace parkrl {

struct PlannerDriverConfig {
  PlannerConfig planner;
  TrackerConfig tracker;
  int max_replans = 3;
};

class PlannerDriver {
 public:
  explicit PlannerDriver(const PlannerDriverConfig& config = {});
  ~PlannerDriver();

  // Plans the env's current episode (call after each reset). Returns whether a path was found.
  bool plan(const ParkingEnv& env);
  // The action for the env's current state (full mode: steering, speed).
  // Without a path it stands still.
  void act(const ParkingEnv& env, float* action);

  const PlanResult& last_plan() const { return last_; }
  // Planning time and expansions of this episode, replans included.
  double planning_time_s() const { return planning_time_s_; }
  int replans() const { return replans_; }
  bool has_path() const { return last_.found; }

 private:
  bool replan(const ParkingEnv& env);

  PlannerDriverConfig config_;
  std::unique_ptr<HybridAStar> planner_;
  std::unique_ptr<PathTracker> tracker_;
  PlanResult last_;
  double planning_time_s_ = 0.0;
  int replans_ = 0;
};

}  // namespace parkrl
