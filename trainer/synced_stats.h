// Running statistics kept equal on every rank of a data-parallel job: each
// rank's batch moments are summed over the ranks (count, sum, then the sum
// of squared deviations from the global mean, in double) and the union's
// moments are merged in. One process takes RunningMeanStd's own path, so a
// single-process run is unchanged.
#pragma once

#include <vector>

#include "trainer/communicator.h"
#include "trainer/running_stats.h"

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
  std::vector<double> sums(d + 1, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) sums[k] += rows[static_cast<size_t>(i) * d + k];
  sums[d] = n;
  comm.sum(sums.data(), sums.size());
  const double count = sums[d];
  if (count <= 0.0) return;
  std::vector<double> mean(d), var(d, 0.0);
  for (int k = 0; k < d; ++k) mean[k] = sums[k] / count;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) {
      const double e = rows[static_cast<size_t>(i) * d + k] - mean[k];
      var[k] += e * e;
    }
  comm.sum(var.data(), var.size());
  for (double& v : var) v /= count;
  stats.merge(mean, var, count);
}

}  // namespace parkrl
