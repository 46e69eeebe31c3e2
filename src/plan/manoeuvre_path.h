// The paths of traffic that parks and unparks (traffic.parking_manoeuvres,
// docs/traffic.md): the route planner's, for another car. A leaving car's
// path is an entering path driven backwards in time, so both ask the same
// question: from the lane into the space.
#pragma once

#include "scenario/generator.h"

namespace parkrl {

// Hybrid A*'s analytic expansion alone (plan/hybrid_astar.h, shot(): a
// collision-free Reeds-Shepp curve, plain or into a funnel) with the
// passenger preset at the other car's size, from each lane pose in turn.
// No search: on the bay lots it found no path that the shots had not
// (docs/traffic.md, "Parking manoeuvres") and took a quarter of the
// generation's time.
ManoeuvrePath planner_manoeuvre_path();

}  // namespace parkrl
