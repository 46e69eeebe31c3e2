// Generalised advantage estimation (Schulman et al. 2016) over a rollout of
// T steps x N envs stored row-major (row = t * N + i). dones[row] = 1 when
// the episode ended at that step (terminated or truncated; a truncation's
// bootstrap is already in its reward), which cuts the recursion there.
#pragma once

#include <vector>

namespace parkrl {

inline void compute_gae(const std::vector<float>& rewards, const std::vector<float>& values,
                        const std::vector<float>& dones, const std::vector<float>& last_values, int steps, int envs,
                        double gamma, double lambda, std::vector<float>* advantages, std::vector<float>* returns) {
  advantages->resize(static_cast<size_t>(steps) * envs);
  returns->resize(advantages->size());
  for (int i = 0; i < envs; ++i) {
    double gae = 0.0;
    for (int t = steps - 1; t >= 0; --t) {
      const int row = t * envs + i;
      const double next_value = t + 1 == steps ? last_values[i] : values[row + envs];
      const double not_done = 1.0 - dones[row];
      const double delta = rewards[row] + gamma * next_value * not_done - values[row];
      gae = delta + gamma * lambda * not_done * gae;
      (*advantages)[row] = static_cast<float>(gae);
      (*returns)[row] = static_cast<float>(gae + values[row]);
    }
  }
}

}  // namespace parkrl
