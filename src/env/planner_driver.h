// PlannerDriver: the classical parker in the environment. At each reset it
// plans with Hybrid A* (plan/hybrid_astar.h) from the car's pose to the
// target, then drives the path through the env's own `full` action space
// with the PathTracker; when the tracking error passes the tracker's bound
// it plans again from where the car is (at most `max_replans` times). The
// baseline of the tiers table and the teacher of learned parkers. One driver
// per env; not thread-safe.
#pragma once

#include <memory>
#include <string>

#include "env/controller.h"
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

// One line on an episode's planning: the last plan (found or why not, its
// length, cusps and expansions), the search time in all and the replans.
std::string describe_plan(const PlanResult& last, double planning_time_s, int replans);

class PlannerDriver : public Controller {
 public:
  explicit PlannerDriver(const PlannerDriverConfig& config = {});
  ~PlannerDriver() override;

  // Plans the env's current episode (call after each reset). Returns whether a path was found.
  bool plan(const ParkingEnv& env);
  void reset(const ParkingEnv& env) override { plan(env); }
  // The action for the env's current state (full mode: steering, speed),
  // from the car's state (the observation is not read; it may be null).
  // Without a path it stands still.
  void act(const ParkingEnv& env, const float* observation, float* action) override;

  bool plans() const override { return true; }
  double planning_time_s() const override { return planning_time_s_; }
  std::string planning_note() const override { return describe_plan(last_, planning_time_s_, replans_); }

  const PlanResult& last_plan() const { return last_; }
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
