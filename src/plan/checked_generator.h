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

// The planner's start placement for start.mode path: Hybrid A* from the
// lane start with the route guide's clearances, the spec's expansion limit
// and no time limit, and the car set on its path where `remaining` of the
// length is left (a reverse curriculum: near 0 the car starts in the
// slot's mouth, at 1 on the lane). The policy trained on it still plans
// nothing at decision time: the planner only places the start.
PathStart planner_path_start(const FeasibilitySpec& feasibility);

// A generator for `spec`, with the planner check installed when the spec
// asks for it, the planner's start placement when its start is on a path,
// and the manoeuvre paths (plan/manoeuvre_path.h) when its traffic parks.
std::shared_ptr<const ScenarioGenerator> make_generator(const ScenarioSpec& spec, uint64_t occupancy_seed = 1);

}  // namespace parkrl
