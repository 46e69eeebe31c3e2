// The gear head: an actor output that keeps a parking manoeuvre's modes
// apart. Full control's action is [steer, speed] in [-1, 1], and from one
// standing pose a teacher may drive off forwards or backwards. A Gaussian
// mean fitted by mean squared error averages the two to a speed inside the
// stop dead band, and the car never moves again (docs/planner_free_parker.md).
// The gear head instead classifies the gear (forwards, stand, backwards)
// and regresses a steering angle per gear and a speed magnitude per moving
// gear, so each mode is fitted to its own labels: a factorised mixture whose
// components are the gears. Written by hand like the rest of the trainer's
// losses, templated on the scalar (float in training, double in the
// finite-difference test); column j of each matrix is sample j.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

#include "trainer/rl/policy_math.h"

namespace parkrl {

enum class GearClass { kForward = 0, kStand = 1, kReverse = 2 };

// Rows of the head: logits of the 3 gears, a steering action per gear,
// a speed magnitude for forwards and for backwards.
constexpr int kGearHeadOutputs = 8;
constexpr int kGearLogitRow = 0;
constexpr int kGearSteerRow = 3;
constexpr int kGearSpeedRow = 6;  // + 0 forwards, + 1 backwards

// A label's gear: its speed action beyond the env's stop dead band.
template <typename S>
GearClass gear_of(S speed_action, S stand_below) {
  if (speed_action > stand_below) return GearClass::kForward;
  if (speed_action < -stand_below) return GearClass::kReverse;
  return GearClass::kStand;
}

// The slowest speed action a moving gear commands: 5 % of the range above
// the dead band, so that the classification, not a small regressed
// magnitude, decides whether the car moves.
template <typename S>
S gear_min_speed(S stand_below) {
  return stand_below + S(0.05) * (S(1) - stand_below);
}

// The env action [steer, speed] of gear `g` from one column of the head,
// with optional noise (standard normal draws times exp(log_std)) on the
// steering and the speed magnitude.
template <typename S>
void gear_action(const S* out, GearClass g, S stand_below, const S* noise, S* action) {
  const int gi = static_cast<int>(g);
  const S steer = out[kGearSteerRow + gi] + (noise != nullptr ? noise[0] : S(0));
  action[0] = std::clamp(steer, S(-1), S(1));
  if (g == GearClass::kStand) {
    action[1] = S(0);
    return;
  }
  const int row = kGearSpeedRow + (g == GearClass::kForward ? 0 : 1);
  const S mag = std::clamp(out[row] + (noise != nullptr ? noise[1] : S(0)), gear_min_speed(stand_below), S(1));
  action[1] = g == GearClass::kForward ? mag : -mag;
}

// The most likely gear of one column.
template <typename S>
GearClass likeliest_gear(const S* out) {
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (out[kGearLogitRow + k] > out[kGearLogitRow + best]) best = k;
  }
  return static_cast<GearClass>(best);
}

// Softmax of one column's gear logits.
template <typename S>
void gear_probabilities(const S* out, S* p) {
  const S top = std::max({out[kGearLogitRow], out[kGearLogitRow + 1], out[kGearLogitRow + 2]});
  S sum = 0;
  for (int k = 0; k < 3; ++k) sum += p[k] = std::exp(out[kGearLogitRow + k] - top);
  for (int k = 0; k < 3; ++k) p[k] /= sum;
}

struct GearCloneStats {
  double cross_entropy = 0.0;  // mean over samples, nats
  double accuracy = 0.0;       // share of samples whose likeliest gear is the label's
  double action_mse = 0.0;     // the deterministic env action against the label, per dimension
};

// Cloning loss of the head `out` (8 x m) on labels (2 x m, env actions):
// the gears' cross-entropy plus the squared error of the label gear's
// steering and (moving gears) speed magnitude, both means over samples.
// Writes dL/dout into `dout`.
template <typename S>
S gear_clone_loss(const Mat<S>& out, const Mat<S>& labels, S stand_below, Mat<S>* dout, GearCloneStats* stats) {
  const int m = static_cast<int>(out.cols());
  dout->setZero(kGearHeadOutputs, m);
  const S inv_m = S(1) / static_cast<S>(m);
  S loss = 0;
  double ce = 0.0, hits = 0.0, se = 0.0;
  for (int j = 0; j < m; ++j) {
    const S* o = out.col(j).data();
    const GearClass g = gear_of(labels(1, j), stand_below);
    const int gi = static_cast<int>(g);
    S p[3];
    gear_probabilities(o, p);
    const S nll = -std::log(std::max(p[gi], S(1e-30)));
    loss += nll * inv_m;
    ce += static_cast<double>(nll);
    for (int k = 0; k < 3; ++k) (*dout)(kGearLogitRow + k, j) = (p[k] - (k == gi ? S(1) : S(0))) * inv_m;
    const S ds = o[kGearSteerRow + gi] - labels(0, j);
    loss += ds * ds * inv_m;
    (*dout)(kGearSteerRow + gi, j) = S(2) * ds * inv_m;
    if (g != GearClass::kStand) {
      const int row = kGearSpeedRow + (g == GearClass::kForward ? 0 : 1);
      const S dv = o[row] - std::abs(labels(1, j));
      loss += dv * dv * inv_m;
      (*dout)(row, j) = S(2) * dv * inv_m;
    }
    const GearClass guess = likeliest_gear(o);
    hits += guess == g ? 1.0 : 0.0;
    S act[2];
    gear_action(o, guess, stand_below, static_cast<const S*>(nullptr), act);
    se += static_cast<double>((act[0] - labels(0, j)) * (act[0] - labels(0, j)) +
                              (act[1] - labels(1, j)) * (act[1] - labels(1, j)));
  }
  if (stats != nullptr) {
    stats->cross_entropy = ce / m;
    stats->accuracy = hits / m;
    stats->action_mse = se / (2.0 * m);
  }
  return loss;
}

}  // namespace parkrl
