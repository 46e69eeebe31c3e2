// Running statistics kept equal on every rank of a data-parallel job: one
// allreduce of each rank's count, sums and sums of squares (double) gives
// the moments of the union of the ranks' batches, which are merged in. (The
// E[x^2] - mean^2 form costs one collective per step instead of two; in
// double it is exact enough for observations of O(100).) One process takes
// RunningMeanStd's own path, so a single-process run is unchanged.
#pragma once

#include <algorithm>
#include <type_traits>
#include <vector>

#include "trainer/rl/communicator.h"
#include "trainer/rl/running_stats.h"

namespace parkrl {

template <typename T>
void update_synced(RunningMeanStd& stats, const T* rows, int n, Communicator& comm) {
  const int d = stats.size();
  if (comm.size() == 1) {
    if constexpr (std::is_same_v<T, float>) {
      stats.update(rows, n);
    } else {
      for (int i = 0; i < n; ++i) stats.update_one(rows[i]);  // d == 1
    }
    return;
  }
  std::vector<double> sums(2 * d + 1, 0.0);  // sums, sums of squares, count
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) {
      const double x = rows[static_cast<size_t>(i) * d + k];
      sums[k] += x;
      sums[d + k] += x * x;
    }
  sums[2 * d] = n;
  comm.sum(sums.data(), sums.size());
  const double count = sums[2 * d];
  if (count <= 0.0) return;
  std::vector<double> mean(d), var(d);
  for (int k = 0; k < d; ++k) {
    mean[k] = sums[k] / count;
    var[k] = std::max(0.0, sums[d + k] / count - mean[k] * mean[k]);
  }
  stats.merge(mean, var, count);
}

}  // namespace parkrl
