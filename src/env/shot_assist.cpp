#include "env/shot_assist.h"

#include "env/planner_driver.h"

namespace parkrl {

ShotAssist::ShotAssist(const ShotAssistConfig& config) : config_(config) {}
ShotAssist::~ShotAssist() = default;

void ShotAssist::reset(const ParkingEnv& env) {
  planner_ = std::make_unique<HybridAStar>(env.world().scenario(), env.vehicle(), config_.planner);
  tracker_ = std::make_unique<PathTracker>(env.vehicle(), config_.tracker);
  driving_ = false;
  step_ = 0;
  took_over_at_ = -1;
}

bool ShotAssist::act(const ParkingEnv& env, float* action) {
  const VehicleState& s = env.world().state();
  if (!driving_ && step_ % config_.check_every_steps == 0) {
    const PlanResult r = planner_->shot(s.pose);
    if (r.found) {
      tracker_->set_path(r.path.poses);
      driving_ = true;
      took_over_at_ = step_;
    }
  }
  ++step_;
  if (!driving_) return false;
  const TrackerCommand cmd = tracker_->command(s.pose, s.speed_m_s, s.steer_rad, env.config().control_period_s);
  command_to_full_action(env.config(), env.vehicle(), cmd.steer_rad, cmd.speed_m_s, action);
  return true;
}

}  // namespace parkrl
