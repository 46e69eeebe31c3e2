#include "env/shot_assist.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "env/action_map.h"
#include "env/action_mask.h"
#include "env/map_slot_edge.h"
#include "env/standing_traffic.h"
#include "env/traffic_wait.h"

namespace parkrl {

PlannerConfig shot_planner_config(const ShotAssistConfig& config, const ParkingEnv& env) {
  PlannerConfig p = config.planner;
  const double allow_m = config.clearance_allowance_m;
  if (allow_m < 0.0) return p;
  const ActionMaskConfig& mask = env.config().action_mask;
  if (!mask.enabled) {
    p.margin_m += allow_m;
    p.slot_margin_m += allow_m;
    return p;
  }
  const ScenarioTarget& target = env.world().scenario().target;
  const Pose2 in_slot{target.box.centre_m.x(), target.box.centre_m.y(), target.box.heading_rad};
  // The mask keeps more room from a faster car: the shot keeps what the
  // mask asks at the fastest the tracker drives it.
  const double top_m_s = std::max(config.tracker.cruise_forward_m_s, config.tracker.cruise_reverse_m_s);
  p.margin_m = std::max(p.margin_m, margin_at_speed_m(mask, top_m_s) + allow_m);
  p.slot_margin_m =
      std::max(p.slot_margin_m, margin_at_speed_m(mask_near_slot(mask, target, in_slot), top_m_s) + allow_m);
  return p;
}

const Scenario& ShotAssist::shot_scenario(const ParkingEnv& env) {
  // Traffic that stands in a space is a parked car to the shot, as to the
  // planner controller (env/standing_traffic.h).
  const Scenario& scenario = scenario_to_plan_on(env.world().scenario(), env.world().traffic(), &with_edge_);
  if (!draws_map_slot_edge(env.config(), scenario.target)) return scenario;
  // The rays and the mask see the slot's edge drawn from the map as a curb:
  // the shot is checked against one there too, or the mask holds a shot
  // that crosses it.
  if (&scenario != &with_edge_) with_edge_ = scenario;
  with_edge_.statics.push_back(map_slot_edge_curb(scenario.target));
  return with_edge_;
}

ShotAssist::ShotAssist(const ShotAssistConfig& config) : config_(config) {}
ShotAssist::~ShotAssist() = default;

void ShotAssist::reset(const ParkingEnv& env) {
  RoutePlannerConfig route;
  route.planner = shot_planner_config(config_, env);
  route.tracker = config_.tracker;
  route.max_replans = 0;  // a shot is driven as it is, or given up
  route_ = std::make_unique<RoutePlanner>(env.vehicle(), route);
  route_->begin(shot_scenario(env));
  driving_ = false;
  step_ = 0;
  took_over_at_ = -1;
  shots_ = 0;
  given_up_ = 0;
  blocked_steps_ = 0;
  traffic_waits_ = 0;
}

bool ShotAssist::may_shoot(const VehicleState& s) const {
  return !driving_ && shots_ < config_.max_shots && step_ % config_.check_every_steps == 0 &&
         std::abs(s.speed_m_s) < config_.take_below_m_s;
}

bool ShotAssist::failed(const TrackerCommand& cmd, const VehicleState& s, const ParkingEnv& env) {
  if (cmd.off_track) return true;
  // A shot that has ended and still drives has ended outside the slot: as
  // good as blocked.
  const bool asked_to_move = cmd.done || std::abs(cmd.speed_m_s) > env.config().standstill_m_s;
  blocked_steps_ = asked_to_move && std::abs(s.speed_m_s) < env.config().standstill_m_s ? blocked_steps_ + 1 : 0;
  const PathTracker::Preview at = route_->tracker().preview();
  if (cmd.segment > best_segment_ || at.remaining_m < best_remaining_m_ - config_.headway_m) {
    best_segment_ = cmd.segment;
    best_remaining_m_ = at.remaining_m;
    steps_without_headway_ = 0;
  } else {
    ++steps_without_headway_;
  }
  return blocked_steps_ >= config_.give_up_after_blocked_steps ||
         steps_without_headway_ >= config_.give_up_without_headway_steps;
}

void ShotAssist::start_shot() {
  driving_ = true;
  blocked_steps_ = 0;
  best_segment_ = 0;
  best_remaining_m_ = std::numeric_limits<double>::infinity();
  steps_without_headway_ = 0;
}

bool ShotAssist::act(const ParkingEnv& env, float* action) {
  const VehicleState& s = env.world().state();
  if (may_shoot(s) && route_->shoot(s.pose)) {
    start_shot();
    if (shots_++ == 0) took_over_at_ = step_;
  }
  ++step_;
  if (!driving_) return false;
  TrackerCommand cmd = route_->command(s.pose, s.speed_m_s, s.steer_rad, env.config().control_period_s);
  if (config_.yield_to_traffic && cmd.speed_m_s != 0.0 &&
      must_wait_for_traffic(env, route_->tracker(), cmd.speed_m_s, config_.traffic_yield)) {
    cmd.speed_m_s = 0.0;  // brake, the steering kept; a wait is not a blocked shot
    ++traffic_waits_;
    steps_without_headway_ = 0;
  }
  if (failed(cmd, s, env)) {
    driving_ = false;
    ++given_up_;
    return false;
  }
  command_to_full_action(env.config(), env.vehicle(), cmd.steer_rad, cmd.speed_m_s, action);
  return true;
}

}  // namespace parkrl
