// ShotAssist: HOPE's hybrid of a policy and Reeds-Shepp curves. Every few
// decisions it asks the route planner (plan/route_planner.h) for a
// collision-free Reeds-Shepp shot (plain or into a funnel) from the car's
// pose to the target; once one exists the route planner drives it, without
// replans, and the policy does not act. A shot that fails is given up and
// the policy drives again: when the tracker finds the car off it, when the
// car stands while the shot asks it to move (the env's action mask holds it
// short of something the map's check did not see), when it gets no nearer
// the shot's end for a while, or when it ends outside the slot. HOPE's car
// follows its shot exactly; the ODE car strays a few centimetres, which is
// why a shot keeps at least the mask's clearance and is not taken from a
// fast car (docs/planner_free_parker.md, "The shot").
// One per env; not thread-safe.
#pragma once

#include <memory>

#include "env/controller.h"
#include "env/parking_env.h"
#include "plan/route_planner.h"
#include "plan/traffic_yield.h"

namespace parkrl {

struct ShotAssistConfig {
  int check_every_steps = 5;  // 0.5 s at the env's 0.1 s decisions
  // A shot is looked for only while the car is slower than this: from a fast
  // car the wheels lag the shot's first arc by the time they take to turn.
  double take_below_m_s = 0.6;
  // The tracked car strays from the shot by a few centimetres: the shot's
  // clearances are the planner's plus this, and with the env's action mask
  // on at least the mask's margins (at the slot and away from it) plus this,
  // so that the mask lets the car drive a shot that passed the check.
  // Negative: the planner's clearances alone.
  double clearance_allowance_m = 0.03;
  // A shot is given up after this many decisions in a row in which it asks
  // the car to move and the car stands.
  int give_up_after_blocked_steps = 10;
  // ... or after this many in which it gets no nearer its end (by
  // headway_m along the shot): the mask's redirects can hold a car
  // rocking back and forth in place. More than a cusp's wait for the
  // wheels (TrackerConfig::max_steer_wait_s).
  int give_up_without_headway_steps = 25;
  double headway_m = 0.05;
  int max_shots = 3;  // per episode; a shot that was given up counts
  // A shot waits for moving traffic as the planner controller does
  // (env/traffic_wait.h); nothing to do on a static lot.
  bool yield_to_traffic = true;
  TrafficYieldConfig traffic_yield;
  PlannerConfig planner;
  TrackerConfig tracker;
};

// The planner that looks for a shot, with its clearances: where the env's
// mask is on, at least the mask's (at the slot and away from it, with its
// speed margin at the tracker's top speed) plus the allowance, else the
// planner's own plus the allowance.
PlannerConfig shot_planner_config(const ShotAssistConfig& config, const ParkingEnv& env);

class ShotAssist {
 public:
  explicit ShotAssist(const ShotAssistConfig& config = {});
  ~ShotAssist();

  // A new episode of `env` (after its reset).
  void reset(const ParkingEnv& env);
  // Writes the assist's action and returns true while a shot drives the car;
  // false: the policy acts.
  bool act(const ParkingEnv& env, float* action);
  bool driving() const { return driving_; }
  // The decision at which the first shot of the episode took over; -1: none.
  int took_over_at_step() const { return took_over_at_; }
  int shots() const { return shots_; }
  int given_up() const { return given_up_; }
  int traffic_waits() const { return traffic_waits_; }  // decisions a shot stood for moving traffic

 private:
  bool may_shoot(const VehicleState& s) const;
  // Whether the shot being driven has failed, from its last command.
  bool failed(const TrackerCommand& cmd, const VehicleState& s, const ParkingEnv& env);
  void start_shot();
  // What the shot is checked against: the env's scenario, with the traffic
  // that stands in a space as parked cars (env/standing_traffic.h) and with
  // the env's map_slot_edge the curb drawn there (kept in with_edge_).
  const Scenario& shot_scenario(const ParkingEnv& env);

  ShotAssistConfig config_;
  std::unique_ptr<RoutePlanner> route_;  // made at each reset, for the env's vehicle
  Scenario with_edge_;  // the scenario with those, when the route planner keeps it
  bool driving_ = false;
  int step_ = 0;
  int took_over_at_ = -1;
  int shots_ = 0;
  int given_up_ = 0;
  int blocked_steps_ = 0;
  // The nearest the car has come to the shot's end: its segment and the
  // metres left in it; decisions since.
  int best_segment_ = 0;
  double best_remaining_m_ = 0.0;
  int steps_without_headway_ = 0;
  int traffic_waits_ = 0;
};

// A controller with the shot: `inner` drives until a shot is clear, the
// shot from then on until it ends or is given up.
class ShotAssisted : public Controller {
 public:
  explicit ShotAssisted(Controller& inner, const ShotAssistConfig& config = {}) : inner_(inner), assist_(config) {}
  void reset(const ParkingEnv& env) override {
    assist_.reset(env);
    inner_.reset(env);
  }
  void act(const ParkingEnv& env, const float* observation, float* action) override {
    if (!assist_.act(env, action)) inner_.act(env, observation, action);
  }
  const ShotAssist& assist() const { return assist_; }

 private:
  Controller& inner_;
  ShotAssist assist_;
};

}  // namespace parkrl
