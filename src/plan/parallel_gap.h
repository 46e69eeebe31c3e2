// The free length of a parallel slot's row at the target: from the nearest
// obstacle behind the slot's centre to the nearest ahead of it, along the
// slot's axis, among those that reach into the slot's width (parked cars,
// pillars; a curb or wall beside the row does not). How tight the slot is
// for the car: the planner controller searches at full lock alone below a
// margin over the car's length (docs/planner.md). Pure.
#pragma once

#include "scenario/scenario.h"

namespace parkrl {

// Infinity for a bay or stall, or where nothing bounds the row on a side.
double parallel_gap_m(const Scenario& scenario);

}  // namespace parkrl
