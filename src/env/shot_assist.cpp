#include "env/shot_assist.h"

#include "env/action_map.h"

namespace parkrl {

ShotAssist::ShotAssist(const ShotAssistConfig& config) : config_(config) {}
ShotAssist::~ShotAssist() = default;

void ShotAssist::reset(const ParkingEnv& env) {
  RoutePlannerConfig route;
  route.planner = config_.planner;
  route.tracker = config_.tracker;
  route.max_replans = 0;  // a shot is driven as it is
  route_ = std::make_unique<RoutePlanner>(env.vehicle(), route);
  route_->begin(env.world().scenario());
  driving_ = false;
  step_ = 0;
  took_over_at_ = -1;
}

bool ShotAssist::act(const ParkingEnv& env, float* action) {
  const VehicleState& s = env.world().state();
  if (!driving_ && step_ % config_.check_every_steps == 0) {
    if (route_->shoot(s.pose)) {
      driving_ = true;
      took_over_at_ = step_;
    }
  }
  ++step_;
  if (!driving_) return false;
  const TrackerCommand cmd = route_->command(s.pose, s.speed_m_s, s.steer_rad, env.config().control_period_s);
  command_to_full_action(env.config(), env.vehicle(), cmd.steer_rad, cmd.speed_m_s, action);
  return true;
}

}  // namespace parkrl
