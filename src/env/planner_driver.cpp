#include "env/planner_driver.h"

#include <cstdio>

#include "core/error.h"

namespace parkrl {

std::string describe_plan(const PlanResult& p, double planning_time_s, int replans) {
  char line[160];
  std::snprintf(line, sizeof(line), "plan: %s, %.1f m, %d cusps, %d expansions, %.1f ms in all, %d replans%s",
                p.found ? "found" : "no path", p.path.length_m, p.path.cusps, p.expansions, 1e3 * planning_time_s, replans,
                p.found ? "" : ": ");
  return line + (p.found ? std::string() : p.why_not);
}

PlannerDriver::PlannerDriver(const PlannerDriverConfig& config) : config_(config) {}
PlannerDriver::~PlannerDriver() = default;

bool PlannerDriver::plan(const ParkingEnv& env) {
  if (env.config().control != ControlMode::kFull) {
    throw InputError("the planner controller drives the full control mode (steering and signed speed), not '" +
                     std::string(to_string(env.config().control)) + "'");
  }
  planner_ = std::make_unique<HybridAStar>(env.world().scenario(), env.vehicle(), config_.planner);
  tracker_ = std::make_unique<PathTracker>(env.vehicle(), config_.tracker);
  planning_time_s_ = 0.0;
  replans_ = 0;
  return replan(env);
}

bool PlannerDriver::replan(const ParkingEnv& env) {
  last_ = planner_->plan(env.world().state().pose);
  planning_time_s_ += last_.time_s;
  if (last_.found) tracker_->set_path(last_.path.poses);
  return last_.found;
}

void PlannerDriver::act(const ParkingEnv& env, const float* /*observation*/, float* action) {
  const VehicleState& s = env.world().state();
  const double dt = env.config().control_period_s;
  if (!last_.found) {
    command_to_full_action(env.config(), env.vehicle(), 0.0, 0.0, action);
    return;
  }
  TrackerCommand cmd = tracker_->command(s.pose, s.speed_m_s, s.steer_rad, dt);
  if (cmd.slow_to_replan && replans_ < config_.max_replans) {
    ++replans_;
    if (replan(env)) cmd = tracker_->command(s.pose, s.speed_m_s, s.steer_rad, dt);
  } else if (cmd.off_track && replans_ < config_.max_replans) {
    cmd.speed_m_s = 0.0;  // stop first, then plan from a standing car
  }
  command_to_full_action(env.config(), env.vehicle(), cmd.steer_rad, cmd.speed_m_s, action);
}

}  // namespace parkrl
