// The drive the simulation benchmarks time (`parkrl bench sim` and
// tests/bench/sim_bench.cpp): a weaving car at parking speeds, reset when it
// collides, leaves the lot or has driven 20 s, with an optional scan per step.
#pragma once

#include <cstdint>

#include "sim/ray_scanner.h"
#include "sim/world.h"

namespace parkrl {

class BenchDrive {
 public:
  BenchDrive(World* world, RayScanner* scanner) : world_(world), scanner_(scanner) {}
  // One physics step (and one scan when a scanner is given).
  void step();
  int64_t steps() const { return steps_; }
  int64_t resets() const { return resets_; }
  double checksum() const { return checksum_; }  // keeps the work observable

 private:
  World* world_;
  RayScanner* scanner_;
  Scan scan_;
  int64_t steps_ = 0;
  int64_t resets_ = 0;
  int episode_steps_ = 0;
  double checksum_ = 0.0;
};

}  // namespace parkrl
