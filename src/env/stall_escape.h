// StallEscape: a planner-free way out of a deterministic policy's loops.
// A policy of the observation alone that meets the same observations again
// gives the same actions again: the learned parker can shuttle back and
// forth on one spot, or stand, until the episode times out. When the car's
// body centre has stayed within radius_m of where it was window_steps
// decisions ago, the escape adds seeded Gaussian noise to the wrapped
// controller's action for the next escape_steps decisions, which moves the
// car to states the policy leaves by itself. The env's action mask still
// applies to every noisy command, so the escape cannot drive into what the
// rays see. The noise is drawn from the episode's scenario seed: the same
// episode gives the same bytes in any order or thread.
// docs/planner_free_parker.md, "The stall escape". One per env; not thread-safe.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/rng.h"
#include "env/controller.h"

namespace parkrl {

struct StallEscapeConfig {
  bool enabled = false;
  int window_steps = 40;  // 4 s at the env's 0.1 s decisions
  double radius_m = 0.5;  // a car that stayed this near for the whole window is stalled
  int escape_steps = 15;  // decisions with noise, then the wrapped controller alone again
  double noise = 0.5;     // standard deviation per action component (actions span [-1, 1])
};

class StallEscape : public Controller {
 public:
  StallEscape(Controller& inner, const StallEscapeConfig& config) : inner_(inner), config_(config) {}
  void reset(const ParkingEnv& env) override;
  void act(const ParkingEnv& env, const float* observation, float* action) override;
  int escapes() const { return escapes_; }  // in this episode

 private:
  // Whether the car stayed within radius_m of its pose window_steps decisions ago.
  bool stalled() const;

  Controller& inner_;
  StallEscapeConfig config_;
  Rng rng_{0};
  std::vector<Vec2> centres_m_;  // the body centre at each decision since the last escape
  int escape_left_ = 0;
  int escapes_ = 0;
};

}  // namespace parkrl
