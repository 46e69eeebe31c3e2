#include "env/replan_teacher.h"

#include <algorithm>

#include "core/error.h"
#include "env/route_guide.h"

namespace parkrl {

namespace {
// DAgger labels states far off the driver's first plan.
constexpr int kDriverReplans = 20;
}  // namespace

ReplanTeacher::ReplanTeacher(const ReplanTeacherConfig& config) : config_(config) {
  if (config_.replan_every < 1) throw InputError("replan teacher: replan_every must be >= 1");
}

ReplanTeacher::~ReplanTeacher() = default;

void ReplanTeacher::begin(const ParkingEnv& env) {
  if (env.config().control != ControlMode::kFull) {
    throw InputError("replan teacher: drives the full control mode (steering and signed speed), not '" +
                     std::string(to_string(env.config().control)) + "'");
  }
  RoutePlannerConfig labelling = guide_route_config(config_.planning);
  labelling.max_replans = 0;
  route_ = std::make_unique<RoutePlanner>(env.vehicle(), labelling);
  route_->begin(env.world().scenario());
  if (!config_.at_standstill) {  // the standstill schedule drives as it labels
    PlannerDriverConfig driving;
    driving.planner = labelling.planner;
    driving.tracker = labelling.tracker;
    driving.max_replans = kDriverReplans;
    driver_ = std::make_unique<PlannerDriver>(driving);
  }
  driver_planned_ = false;  // planned when the teacher first drives: DAgger's learner may drive it all
  has_path_ = false;
  since_plan_ = 0;
  plans_ = 0;
  failed_ = 0;
}

bool ReplanTeacher::plan_from(const VehicleState& state) {
  ++plans_;
  const bool found = route_->plan(state.pose);
  if (!found) ++failed_;
  return found;
}

TrackerCommand ReplanTeacher::command(const VehicleState& state, double dt_s) {
  // A fresh path may open with a segment the standing car has already driven
  // (a few centimetres short of a cusp): the tracker closes it with a stop and
  // moves on, so ask again until it commands the segment to drive. A stop
  // that closes nothing (braking, or turning the wheels at a cusp) is the command.
  TrackerCommand cmd;
  const PathTracker& tracker = route_->tracker();
  for (int i = 0; i <= tracker.segments(); ++i) {
    const int before = tracker.segment();
    cmd = route_->command(state.pose, state.speed_m_s, state.steer_rad, dt_s);
    if (cmd.speed_m_s != 0.0 || cmd.done || tracker.finished() || tracker.segment() == before) break;
  }
  return cmd;
}

void ReplanTeacher::drive(const ParkingEnv& env, const float* label, float* action) {
  if (config_.at_standstill) {
    std::copy(label, label + env.spec().action_size, action);
    return;
  }
  if (!driver_planned_) driver_->plan(env);
  driver_planned_ = true;
  driver_->act(env, nullptr, action);
}

bool ReplanTeacher::act(const ParkingEnv& env, float* action) {
  const VehicleState& s = env.world().state();
  const bool due = config_.at_standstill ? env.standing() : since_plan_ % config_.replan_every == 0;
  ++since_plan_;
  if (due) has_path_ = plan_from(s);
  if (!has_path_) {
    command_to_full_action(env.config(), env.vehicle(), s.steer_rad, 0.0, action);
    return false;
  }
  TrackerCommand cmd = command(s, env.config().control_period_s);
  if (config_.at_standstill && cmd.off_track) cmd.speed_m_s = 0.0;  // stop, then plan from where the car stands
  command_to_full_action(env.config(), env.vehicle(), cmd.steer_rad, cmd.speed_m_s, action);
  return config_.at_standstill || due;
}

}  // namespace parkrl
