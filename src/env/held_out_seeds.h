// The held-out scenarios of evaluation, shared by `parkrl eval` (a trained
// policy) and `parkrl drive`, `bench clone` and `bench decide` (built-in
// controllers and cloned policies), so that every controller meets the same
// problems and none of them is one that training draws.
#pragma once

#include <cstdint>

namespace parkrl {

// Training draws scenario seeds from Rng::stream(run seed, env id);
// evaluation from streams of (seed ^ this), which training never uses.
constexpr uint64_t kEvalSeedDomain = 0xe7a1'5eed'0000'0000ULL;

// The scenario seed of held-out episode i for evaluation seed `seed`.
uint64_t eval_scenario_seed(uint64_t seed, int i);

// The scenario seed of scenario i of `parkrl generate --seed seed` (and of
// the Python module's generate()).
uint64_t generated_scenario_seed(uint64_t seed, int i);
// The most scenarios one call generates (`parkrl generate --count`,
// `parkrl plan --count`, the Python module's generate()): a file each.
constexpr int kMaxGeneratedScenarios = 100'000;

}  // namespace parkrl
