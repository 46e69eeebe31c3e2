#include "plan/route_planner.h"

namespace parkrl {

RoutePlanner::RoutePlanner(const VehicleParams& vehicle, const RoutePlannerConfig& config)
    : config_(config), vehicle_(vehicle), planner_(config.planner, config.fallback, config.fallback_alone_below_gap_margin_m), tracker_(vehicle, config.tracker) {}

RoutePlanner::~RoutePlanner() = default;

void RoutePlanner::begin(const Scenario& scenario) {
  planner_.begin(scenario, vehicle_);
  tracker_.set_path({});
  last_ = PlanResult{};
  replans_ = 0;
  stopping_to_replan_ = false;
}

bool RoutePlanner::plan(const Pose2& from) {
  last_ = planner_.plan(from);
  tracker_.set_path(last_.found ? last_.path.poses : std::vector<GearPose>{});
  return last_.found;
}

bool RoutePlanner::shoot(const Pose2& from) {
  PlanResult shot = planner_.shot(from);
  if (!shot.found) return false;
  last_ = std::move(shot);
  tracker_.set_path(last_.path.poses);
  return true;
}

TrackerCommand RoutePlanner::command(const Pose2& pose_centre, double speed_m_s, double steer_rad, double dt_s) {
  stopping_to_replan_ = false;
  if (!last_.found) return TrackerCommand{};
  TrackerCommand cmd = tracker_.command(pose_centre, speed_m_s, steer_rad, dt_s);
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
