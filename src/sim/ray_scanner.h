// RayScanner: casts one ODE ray geom per RayLayout ray against a World's
// static space, at the layout's mount height, levelled (the rays stay
// horizontal when the body pitches). Owns its noise RNG; one scanner per
// thread at a time.
#pragma once

#include <cstdint>

#include "core/rng.h"
#include "scenario/ray_layout.h"
#include "sim/scan.h"
#include "sim/world.h"

struct dxGeom;

namespace parkrl {

class RayScanner {
 public:
  explicit RayScanner(RayLayout layout, uint64_t noise_seed = 0);
  ~RayScanner();
  RayScanner(const RayScanner&) = delete;
  RayScanner& operator=(const RayScanner&) = delete;

  // Fills `out` (sized once, then reused: no allocation per scan).
  void scan(const World& world, Scan* out);
  // Restarts the noise stream (the environment does this per episode).
  void reseed(uint64_t noise_seed) { rng_ = Rng(noise_seed); }
  const RayLayout& layout() const { return layout_; }

 private:
  RayLayout layout_;
  Rng rng_;
  dxGeom* ray_ = nullptr;
};

}  // namespace parkrl
