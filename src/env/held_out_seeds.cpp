#include "env/held_out_seeds.h"

#include "core/rng.h"

namespace parkrl {

uint64_t eval_scenario_seed(uint64_t seed, int i) {
  return Rng::stream(seed ^ kEvalSeedDomain, static_cast<uint64_t>(i)).next_u64();
}

uint64_t generated_scenario_seed(uint64_t seed, int i) { return Rng::stream(seed, static_cast<uint64_t>(i)).next_u64(); }

}  // namespace parkrl
