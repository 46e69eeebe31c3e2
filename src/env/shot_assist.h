// ShotAssist: HOPE's hybrid of a policy and Reeds-Shepp curves. Every few
// decisions it asks the route planner (plan/route_planner.h) for a
// collision-free Reeds-Shepp shot (plain or into a funnel) from the car's
// pose to the target; once one exists the route planner drives it to the
// end, without replans, and the policy no longer acts. One per env; not
// thread-safe.
#pragma once

#include <memory>

#include "env/controller.h"
#include "env/parking_env.h"
#include "plan/route_planner.h"

namespace parkrl {

struct ShotAssistConfig {
  int check_every_steps = 5;  // 0.5 s at the env's 0.1 s decisions
  PlannerConfig planner;
  TrackerConfig tracker;
};

class ShotAssist {
 public:
  explicit ShotAssist(const ShotAssistConfig& config = {});
  ~ShotAssist();

  // A new episode of `env` (after its reset).
  void reset(const ParkingEnv& env);
  // Writes the assist's action and returns true once a shot drives the car;
  // false: the policy acts.
  bool act(const ParkingEnv& env, float* action);
  bool driving() const { return driving_; }
  int took_over_at_step() const { return took_over_at_; }

 private:
  ShotAssistConfig config_;
  std::unique_ptr<RoutePlanner> route_;  // made at each reset, for the env's vehicle
  bool driving_ = false;
  int step_ = 0;
  int took_over_at_ = -1;
};

// A controller with the shot: `inner` drives until a shot is clear, the
// shot from then on (inner is not asked again in that episode).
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
