// A value drawn uniformly from a spec's range (its one value when lo == hi,
// without a draw: a fixed key does not shift the stream). Internal to
// src/scenario: the generator's stages share it.
#pragma once

#include "core/rng.h"
#include "scenario/spec.h"

namespace parkrl {

inline double draw(const Range& r, Rng& rng) { return r.lo == r.hi ? r.lo : rng.uniform(r.lo, r.hi); }

}  // namespace parkrl
