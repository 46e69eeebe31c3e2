#include "plan/route_planner.h"

#include <cmath>

namespace parkrl {

RoutePlanner::RoutePlanner(const VehicleParams& vehicle, const RoutePlannerConfig& config)
    : config_(config), vehicle_(vehicle), planner_(config.planner, config.fallback, config.fallback_alone_below_gap_margin_m), tracker_(vehicle, config.tracker) {}

RoutePlanner::~RoutePlanner() = default;

void RoutePlanner::begin(const Scenario& scenario) {
  planner_.begin(scenario, vehicle_);
  scenario_ = &scenario;
  earlier_planning_time_s_ = 0.0;
  tracker_.set_path({});
  last_ = PlanResult{};
  replans_ = 0;
  stopping_to_replan_ = false;
  detouring_ = false;
}

bool RoutePlanner::plan(const Pose2& from) {
  last_ = planner_.plan(from);
  tracker_.set_path(last_.found ? last_.path.poses : std::vector<GearPose>{});
  return last_.found;
}

bool RoutePlanner::replan_on(const Scenario& scenario, const Pose2& from) {
  earlier_planning_time_s_ += planner_.planning_time_s();
  planner_.begin(scenario, vehicle_);
  PlanResult around = planner_.plan(from);
  if (!around.found) {
    earlier_planning_time_s_ += planner_.planning_time_s();
    planner_.begin(*scenario_, vehicle_);
    return false;
  }
  scenario_ = &scenario;
  detouring_ = false;
  last_ = std::move(around);
  tracker_.set_path(last_.path.poses);
  return true;
}

bool RoutePlanner::shoot(const Pose2& from) {
  PlanResult shot = planner_.shot(from);
  if (!shot.found) return false;
  last_ = std::move(shot);
  tracker_.set_path(last_.path.poses);
  return true;
}

void RoutePlanner::detour(const std::vector<GearPose>& path) {
  tracker_.set_path(path);
  detouring_ = true;
}

TrackerCommand RoutePlanner::command(const Pose2& pose_centre, double speed_m_s, double steer_rad, double dt_s) {
  stopping_to_replan_ = false;
  if (!last_.found) return TrackerCommand{};
  TrackerCommand cmd = tracker_.command(pose_centre, speed_m_s, steer_rad, dt_s);
  if (detouring_) {
    if (!cmd.done && !cmd.off_track) return cmd;
    if (std::abs(speed_m_s) >= config_.tracker.replan_below_m_s) {
      stopping_to_replan_ = true;
      cmd.speed_m_s = 0.0;
      return cmd;
    }
    detouring_ = false;
    if (!plan(pose_centre)) return TrackerCommand{};
    return tracker_.command(pose_centre, speed_m_s, steer_rad, dt_s);
  }
  if (!cmd.off_track || replans_ >= config_.max_replans) return cmd;
  if (!cmd.slow_to_replan) {
    stopping_to_replan_ = true;
    cmd.speed_m_s = 0.0;
    return cmd;
  }
  ++replans_;
  if (!plan(pose_centre)) return TrackerCommand{};
  return tracker_.command(pose_centre, speed_m_s, steer_rad, dt_s);
}

}  // namespace parkrl
