// PlannerDriver: the classical parker in the environment. At each reset it
// plans a route (plan/route_planner.h: Hybrid A*, tracking, replans from
// where the car is when it leaves the route) from the car's pose to the
// target, and drives it through the env's own `full` action space. Moving
// vehicles that stand in a space at the reset (a car still parked before it
// pulls out) are obstacles of the plan, as the parked cars are; against the
// others it waits, gets out of their way, or plans around those that stand
// in its way (docs/traffic.md, "The planner's speed planning"). The
// baseline of the tiers table and the teacher of learned parkers. One driver
// per env; not thread-safe.
#pragma once

#include <memory>
#include <string>

#include "env/controller.h"
#include "env/parking_env.h"
#include "plan/footprint_checker.h"
#include "plan/route_planner.h"
#include "plan/traffic_escape.h"
#include "plan/traffic_yield.h"

namespace parkrl {

// The driver's settings: its route planner's, and its speed planning
// against moving traffic (plan/traffic_yield.h; nothing to do on a static lot).
struct PlannerDriverConfig : RoutePlannerConfig {
  bool yield_to_traffic = true;
  TrafficYieldConfig traffic_yield;
  // Where waiting would not help, a short drive out of the way, then a
  // route planned again (plan/traffic_escape.h); off: drive on.
  bool escape_traffic = true;
  TrafficEscapeConfig traffic_escape;
  // After waiting this long in a row, a route planned again with every
  // vehicle that stands as an obstacle (one held for the car, or queued,
  // may stand in its way for good), at most `max_blocked_replans` times.
  double blocked_replan_after_s = 3.0;
  int max_blocked_replans = 3;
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
  // Whether the car should stand for moving traffic now (config_.traffic_yield);
  // may put the route planner on a detour out of the way instead.
  bool must_wait(const ParkingEnv& env, const TrackerCommand& command);
  // The route again, around every standing vehicle (blocked_replan_after_s).
  void replan_around_standing(const ParkingEnv& env);
  void set_statics(const Scenario& planned_on, const VehicleParams& vehicle);

  PlannerDriverConfig config_;
  std::unique_ptr<RoutePlanner> route_;  // made at each plan, for the env's vehicle
  // What the route planner plans on where the lot has traffic (env/standing_traffic.h).
  Scenario planned_on_;
  std::unique_ptr<Scenario> planned_around_;  // ... and the last replan's around standing vehicles
  std::unique_ptr<FootprintChecker> statics_;  // of what is planned on, for the escapes; on a lot with traffic
  int yields_ = 0;  // decisions of this episode at which the car waited for moving traffic
  int escapes_ = 0;  // detours out of moving traffic's way this episode
  int waiting_ = 0;  // decisions in a row at which the car waited
  int blocked_replans_ = 0;
};

}  // namespace parkrl
