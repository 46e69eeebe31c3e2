// A hyperparameter over training progress (0 at the start, 1 at the end):
// constant, or linear from `start` to `end` (ML-Agents' "linear" decays to 0).
#pragma once

namespace parkrl {

struct Schedule {
  enum class Kind { kConstant, kLinear };
  Kind kind = Kind::kConstant;
  double start = 0.0;
  double end = 0.0;
  double at(double progress) const {
    if (kind == Kind::kConstant) return start;
    const double p = progress < 0.0 ? 0.0 : (progress > 1.0 ? 1.0 : progress);
    return start + (end - start) * p;
  }
  bool operator==(const Schedule&) const = default;
};

}  // namespace parkrl
