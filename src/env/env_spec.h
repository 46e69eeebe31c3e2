// EnvSpec: the shapes and bounds of an environment's observation and action
// (EnvPool's spec; the environment contract in
// docs/architecture.md). Actions outside the bounds are clipped.
#pragma once

#include <vector>

namespace parkrl {

struct EnvSpec {
  int observation_size = 0;
  std::vector<float> observation_low;
  std::vector<float> observation_high;
  int action_size = 0;
  std::vector<float> action_low;
  std::vector<float> action_high;
  double control_period_s = 0.1;
  int max_steps = 0;
};

}  // namespace parkrl
