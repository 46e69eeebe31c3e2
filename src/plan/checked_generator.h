// Scenario generators with the planner as their feasibility oracle: every
// command and the trainer make generators here, so that a spec with
// `feasibility: {require_path: true}` gets scenarios the planner can solve.
// Thread-safe: the check builds its own planner per call.
#pragma once

#include <cstdint>
#include <memory>

#include "plan/planner_config.h"
#include "scenario/generator.h"

namespace parkrl {

// The oracle's planner: the spec's clearance everywhere, the car's whole
// steering range, the spec's expansion limit and no time limit (the count
// decides: same seed, same answer).
PlannerConfig oracle_planner_config(const FeasibilitySpec& feasibility);

// "" when the oracle's planner finds a path from the start to the target,
// else its reason.
ScenarioCheck planner_check(const FeasibilitySpec& feasibility);

// A generator for `spec`, with the planner check installed when the spec asks for it.
std::shared_ptr<const ScenarioGenerator> make_generator(const ScenarioSpec& spec, uint64_t occupancy_seed = 1);

}  // namespace parkrl
