// PlannerDriver: the classical parker in the environment. At each reset it
// plans a route (plan/route_planner.h: Hybrid A*, tracking, replans from
// where the car is when it leaves the route) from the car's pose to the
// target, and drives it through the env's own `full` action space. Moving
// vehicles that stand in a space at the reset (a car still parked before it
// pulls out) are obstacles of the plan, as the parked cars are. The
// baseline of the tiers table and the teacher of learned parkers. One driver
// per env; not thread-safe.
#pragma once

#include <memory>
#include <string>

#include "env/controller.h"
#include "env/parking_env.h"
#include "plan/route_planner.h"
#include "plan/traffic_yield.h"

namespace parkrl {

// The driver's settings: its route planner's, and its speed planning
// against moving traffic (plan/traffic_yield.h; nothing to do on a static lot).
struct PlannerDriverConfig : RoutePlannerConfig {
  bool yield_to_traffic = true;
  TrafficYieldConfig traffic_yield;
};
// The planner row's: `parkrl plan`'s search bounded by its expansion count
// alone (no wall clock, so that a seed drives the same episodes at any load
// and any --jobs), a fallback search at full lock, the tuned tracker, 3 replans.
PlannerDriverConfig planner_driver_config();

// One line on an episode's planning: the last plan (found or why not, its
// length, cusps and expansions), the search time in all and the replans.
std::string describe_plan(const PlanResult& last, double planning_time_s, int replans);

class PlannerDriver : public Controller {
 public:
  explicit PlannerDriver(const PlannerDriverConfig& config = planner_driver_config());
  ~PlannerDriver() override;

  // Plans the env's current episode (call after each reset). Returns whether a path was found.
  bool plan(const ParkingEnv& env);
  void reset(const ParkingEnv& env) override { plan(env); }
  // The action for the env's current state (full mode: steering, speed),
  // from the car's state (the observation is not read; it may be null).
  // Without a path it stands still.
  void act(const ParkingEnv& env, const float* observation, float* action) override;

  bool plans() const override { return true; }
  double planning_time_s() const override { return route_ ? route_->planning_time_s() : 0.0; }
  std::string planning_note() const override;

  const PlanResult& last_plan() const;
  int replans() const { return route_ ? route_->replans() : 0; }
  bool has_path() const { return route_ && route_->has_route(); }

 private:
  // Whether driving on would meet moving traffic now (config_.traffic_yield).
  bool must_wait(const ParkingEnv& env, const TrackerCommand& command) const;

  PlannerDriverConfig config_;
  std::unique_ptr<RoutePlanner> route_;  // made at each plan, for the env's vehicle
  // What the route planner plans on where the lot has traffic (env/standing_traffic.h).
  Scenario planned_on_;
  int yields_ = 0;  // decisions of this episode at which the car waited for moving traffic
};

}  // namespace parkrl
