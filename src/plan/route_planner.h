// RoutePlanner: a route to the target slot, tracked, and planned again from
// the car when it leaves it. The one implementation of plan, track and
// replan, for every controller that drives a planned route: the route guide
// (env/route_guide.h), the planner driver (env/planner_driver.h) and the
// shot assist (env/shot_assist.h). Its rules:
// - a route is searched with the first configuration, and with the fallback
//   where that finds none (FallbackPlanner), or is a Reeds-Shepp shot alone;
// - when the tracker finds the car off the route, the command is a stop
//   (the tracker's steering kept) until the car is slow enough to plan from
//   (TrackerConfig::replan_below_m_s), then a route from where it stands: at
//   most `max_replans` per episode, beyond which the car tracks the route it
//   has;
// - a detour (an escape from moving traffic) is driven to its end, and
//   then a route is planned from where the car stands; a replan on
//   another scenario (replan_on: around vehicles standing in the way) keeps
//   the old route where it finds none. Neither counts against max_replans;
// - without a route (none found, or a replan that found none) the command
//   is a stop with the wheels centred, until the next episode: a standing
//   car would only plan the same search again.
// Settings by value; one per car; not thread-safe.
#pragma once

#include <optional>

#include "plan/fallback_planner.h"
#include "plan/path_tracker.h"
#include "plan/planner_config.h"
#include "scenario/scenario.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

struct RoutePlannerConfig {
  PlannerConfig planner;
  std::optional<PlannerConfig> fallback;  // a second search where the first finds no path
  // > 0: the fallback searches alone into a parallel slot whose free gap is
  // shorter than the car by less than this (FallbackPlanner).
  double fallback_alone_below_gap_margin_m = 0.0;
  TrackerConfig tracker;
  int max_replans = 3;
};

class RoutePlanner {
 public:
  RoutePlanner(const VehicleParams& vehicle, const RoutePlannerConfig& config);
  ~RoutePlanner();

  // A new episode on `scenario` (kept by reference until the next begin):
  // no route yet, the replans and the planning time back at 0.
  void begin(const Scenario& scenario);
  // A route from the body-centre pose `from` by search; whether one was found.
  bool plan(const Pose2& from);
  // A route by the first configuration's Reeds-Shepp shot alone (plain or
  // into a funnel); the route is unchanged when there is none.
  bool shoot(const Pose2& from);
  // A route from `from` on `scenario` (kept by reference from then on, in
  // place of begin()'s); where none is found there, the planner goes back
  // to the scenario it had and the route is kept. Not counted against
  // max_replans (its caller bounds its own).
  bool replan_on(const Scenario& scenario, const Pose2& from);
  // Drive `path` (body-centre poses with gears, from the car) in place of
  // the route, then plan a route again from where it ends: a way out of
  // moving traffic (plan/traffic_escape.h). Such replans do not count
  // against max_replans.
  void detour(const std::vector<GearPose>& path);
  // The command for the car's state (the rules above); may replan.
  TrackerCommand command(const Pose2& pose_centre, double speed_m_s, double steer_rad, double dt_s);
  // Whether the last command was a stop before a replan (off the route, too fast to plan from).
  bool stopping_to_replan() const { return stopping_to_replan_; }

  bool has_route() const { return last_.found; }
  // The last search's or shot's result (a failed shot leaves it as it was).
  const PlanResult& last_plan() const { return last_; }
  int replans() const { return replans_; }
  double planning_time_s() const { return earlier_planning_time_s_ + planner_.planning_time_s(); }
  const PathTracker& tracker() const { return tracker_; }

 private:
  RoutePlannerConfig config_;
  VehicleParams vehicle_;
  FallbackPlanner planner_;
  PathTracker tracker_;
  PlanResult last_;
  int replans_ = 0;
  bool stopping_to_replan_ = false;
  bool detouring_ = false;
  const Scenario* scenario_ = nullptr;  // planned on
  double earlier_planning_time_s_ = 0.0;  // on the scenarios before replan_on's
};

}  // namespace parkrl
