#include "env/planner_driver.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "env/action_map.h"
#include "env/standing_traffic.h"
#include "env/traffic_wait.h"

namespace parkrl {

std::string describe_plan(const PlanResult& p, double planning_time_s, int replans) {
  char line[160];
  std::snprintf(line, sizeof(line), "plan: %s, %.1f m, %d cusps, %d expansions, %.1f ms in all, %d replans%s",
                p.found ? "found" : "no path", p.path.length_m, p.path.cusps, p.expansions, 1e3 * planning_time_s, replans,
                p.found ? "" : ": ");
  return line + (p.found ? std::string() : p.why_not);
}

PlannerDriverConfig planner_driver_config() {
  PlannerDriverConfig c;
  c.planner.max_time_s = std::numeric_limits<double>::infinity();
  // The tuned tracker (docs/tiers/tracker_sweep.md): the fastest cruising
  // and braking of the sweep that parked as often as the tracker's defaults
  // on every tier of the tuning seed, so that the planner row is not slow for
  // want of tuning. The guide's and the shot's trackers keep the defaults
  // (the shipped parkers learnt with them).
  c.tracker.cruise_forward_m_s = 2.0;
  c.tracker.cruise_reverse_m_s = 1.5;
  c.tracker.decel_m_s2 = 1.2;
  // A shorter forward preview: the wheels turn at 1 rad/s, so a change of
  // curvature previewed 0.3 m + 0.3 s ahead is steered to well before the
  // path turns, and on a long arc near lock the heading falls behind and the
  // front corner swings across to the parked car ahead. The speed is then
  // chosen for the shorter lead the steering gets; backwards the longer
  // preview parks more (docs/tiers/tracker_sweep.md, "The curvature preview").
  c.tracker.preview_m = 0.1;
  c.tracker.preview_s = 0.15;
  c.tracker.steer_room_m = 0.15;
  // Into a parallel slot, the funnel goals after 5 % of the budget instead
  // of 30 %, and the last-resort clearance after 15 %: a tight slot that
  // plain shots cannot end in spent a third of the budget first
  // (docs/planner.md, "The planner controller's settings").
  c.planner.stage_shares_parallel = {0.05, 0.1, 0.85};
  // Where that finds no path, a search at the car's full steering lock: the
  // tightest slots have no way in within 92 % of it.
  PlannerConfig full_lock = c.planner;
  full_lock.steer_limit_fraction = 1.0;
  c.fallback = full_lock;
  // Into a parallel slot whose free gap is less than 1.55 m longer than the
  // car, the full-lock search alone: there the first search found a way in
  // only now and then, after spending its whole budget on most
  // (docs/planner.md, "The planner controller's settings").
  c.fallback_alone_below_gap_margin_m = 1.55;
  return c;
}

PlannerDriver::PlannerDriver(const PlannerDriverConfig& config) : config_(config) {}
PlannerDriver::~PlannerDriver() = default;

bool PlannerDriver::plan(const ParkingEnv& env) {
  if (env.config().control != ControlMode::kFull) {
    throw InputError("the planner controller drives the full control mode (steering and signed speed), not '" +
                     std::string(to_string(env.config().control)) + "'");
  }
  route_ = std::make_unique<RoutePlanner>(env.vehicle(), config_);  // this env's car
  yields_ = 0;
  escapes_ = 0;
  waiting_ = 0;
  blocked_replans_ = 0;
  const Scenario& on = scenario_to_plan_on(env.world().scenario(), env.world().traffic(), &planned_on_);
  statics_.reset();
  if (&on == &planned_on_) set_statics(on, env.vehicle());  // a lot with traffic
  route_->begin(on);
  return route_->plan(env.world().state().pose);
}

void PlannerDriver::set_statics(const Scenario& planned_on, const VehicleParams& vehicle) {
  statics_ = std::make_unique<FootprintChecker>(planned_on, vehicle.length_m, vehicle.width_m,
                                                config_.traffic_escape.statics_margin_m);
}

void PlannerDriver::replan_around_standing(const ParkingEnv& env) {
  ++blocked_replans_;
  waiting_ = 0;
  // The route planner keeps the scenario it plans on by reference: the
  // old one stays until the new one has a route.
  auto around = std::make_unique<Scenario>(
      with_standing_traffic(env.world().scenario(), env.world().traffic(), StandingIn::kAnywhere));
  if (!route_->replan_on(*around, env.world().state().pose)) return;
  set_statics(*around, env.vehicle());
  planned_around_ = std::move(around);
}

const PlanResult& PlannerDriver::last_plan() const {
  static const PlanResult kNone;
  return route_ ? route_->last_plan() : kNone;
}

void PlannerDriver::act(const ParkingEnv& env, const float* /*observation*/, float* action) {
  const VehicleState& s = env.world().state();
  TrackerCommand cmd = route_ ? route_->command(s.pose, s.speed_m_s, s.steer_rad, env.config().control_period_s)
                              : TrackerCommand{};
  if (cmd.speed_m_s != 0.0 && must_wait(env, cmd)) {
    cmd.speed_m_s = 0.0;  // brake, the steering kept
    ++yields_;
    ++waiting_;
  } else {
    waiting_ = 0;
  }
  if (route_ && waiting_ * env.config().control_period_s >= config_.blocked_replan_after_s &&
      blocked_replans_ < config_.max_blocked_replans && std::abs(s.speed_m_s) < config_.tracker.replan_below_m_s) {
    replan_around_standing(env);
  }
  command_to_full_action(env.config(), env.vehicle(), cmd.steer_rad, cmd.speed_m_s, action);
}

bool PlannerDriver::must_wait(const ParkingEnv& env, const TrackerCommand& cmd) {
  if (!config_.yield_to_traffic || !route_) return false;
  const YieldAdvice advice = traffic_advice(env, route_->tracker(), cmd.speed_m_s, config_.traffic_yield);
  if (advice != YieldAdvice::kEvade || !config_.escape_traffic || !statics_) return advice == YieldAdvice::kWait;
  const std::optional<std::vector<GearPose>> escape =
      escape_path(env.world().state().pose, env.world().state().speed_m_s, env.world().state().steer_rad, env.vehicle(),
                  *statics_, traffic_obstacles(env, config_.traffic_yield),
                  config_.traffic_yield, config_.traffic_escape);
  if (!escape) return false;  // no way out: driving on is as good as standing
  route_->detour(*escape);
  ++escapes_;
  return true;  // stand this decision; the detour's command from the next
}

std::string PlannerDriver::planning_note() const {
  std::string note = describe_plan(last_plan(), planning_time_s(), replans());
  if (yields_ > 0) note += ", waited " + std::to_string(yields_) + " decisions for traffic";
  if (escapes_ > 0) note += ", " + std::to_string(escapes_) + (escapes_ == 1 ? " escape" : " escapes") + " from traffic";
  if (blocked_replans_ > 0) {
    note += ", " + std::to_string(blocked_replans_) + (blocked_replans_ == 1 ? " replan" : " replans") +
            " around standing traffic";
  }
  return note;
}

}  // namespace parkrl
