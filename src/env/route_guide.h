// RouteGuide: the planner's route as part of what a learner sees. At each
// reset it plans (plan/route_planner.h: Hybrid A*, then the planner
// driver's narrower clearances) from the start to the target; after every
// decision the route planner finds where the car stands on the route, and
// replans from the car when it is off the route and nearly stopped (a
// bounded number of times). The `guided`
// observation appends the route ahead of the car (docs/learned_parker.md);
// the tracker's command on the same route is the expert's action for
// imitation, so labels and observations always refer to one route.
// One guide per env; not thread-safe.
#pragma once

#include <memory>

#include "env/action_map.h"
#include "env/env_config.h"
#include "plan/route_planner.h"
#include "scenario/scenario.h"
#include "sim/vehicle_state.h"

namespace parkrl {

// The guide's part of the `guided` observation, in floats (observation.h).
constexpr int kGuideFeatureCount = 30;

class RouteGuide {
 public:
  RouteGuide(const VehicleParams& vehicle, const GuideConfig& config);
  ~RouteGuide();

  // A new episode: plans from the car's state and takes the first command.
  void begin(const Scenario& scenario, const VehicleState& state, double dt_s);
  // After a decision: progress along the route, a replan when due.
  void update(const VehicleState& state, double dt_s);

  bool has_route() const { return route_.has_route(); }
  // The expert's command for the current state (single-track angle, signed
  // speed): the tracker's, but a stop while the car is off the route and
  // still too fast to plan from.
  double expert_steer_rad() const { return command_.steer_rad; }
  double expert_speed_m_s() const { return command_.speed_m_s; }
  // kGuideFeatureCount floats in [-1, 1] for the car's body-centre pose.
  void write_features(const Pose2& car_centre, float* out) const;

  const PlanResult& last_plan() const { return route_.last_plan(); }
  int replans() const { return route_.replans(); }
  double planning_time_s() const { return route_.planning_time_s(); }

 private:
  VehicleParams vehicle_;
  RoutePlanner route_;
  TrackerCommand command_;
};

// The tracker settings for a learner's teacher: the planner driver's, but
// with labels a regressing network can follow (route_guide.cpp says why).
TrackerConfig guide_tracker_config();
// The guide's searches: its clearances, and the planner driver's where
// those leave no way; budgets in expansions (no wall clock), so that a seed
// gives the same route at any load.
PlannerConfig guide_planner_config(const GuideConfig& config);
PlannerConfig guide_fallback_config(const GuideConfig& config);
// All of the guide's route planning: those searches, its tracker, its replans.
RoutePlannerConfig guide_route_config(const GuideConfig& config);

}  // namespace parkrl
