// Seeded random numbers with results fixed by this code alone: the C++
// standard leaves the algorithms of std::*_distribution to the library, so
// parkrl draws uniforms and normals itself (xoshiro256** on a SplitMix64
// seed) to give the same bytes on every platform. Not thread-safe: each
// environment or generator owns its Rng (docs/architecture.md, determinism).
#pragma once

#include <array>
#include <cstdint>

namespace parkrl {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0);
  // An independent stream for (seed, stream id), e.g. (run seed, env id).
  static Rng stream(uint64_t seed, uint64_t stream_id);

  uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n); n > 0.
  uint64_t uniform_index(uint64_t n);
  int uniform_int(int lo, int hi_inclusive);
  bool bernoulli(double p) { return uniform01() < p; }
  // Standard normal by the Box-Muller transform (no cached second value, so
  // the state is just the four words).
  double normal(double mean = 0.0, double stddev = 1.0);
  double exponential(double rate);

  // The four state words, for checkpoints.
  std::array<uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  void set_state(const std::array<uint64_t, 4>& s) {
    for (int i = 0; i < 4; ++i) s_[i] = s[i];
  }

 private:
  uint64_t s_[4];
};

// SplitMix64 step: used to derive seeds.
uint64_t splitmix64(uint64_t& state);

}  // namespace parkrl
