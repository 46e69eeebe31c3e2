// What the route planner plans on where the lot has moving traffic: the
// scenario with every vehicle that stands in a space now (a car still
// parked before it pulls out) as a parked car. One standing in a lane is
// traffic, which the speed planning waits for (plan/traffic_yield.h): a
// route planned around a queue would be blocked by cars that drive on.
// The route planner keeps its scenario by reference, so its owner keeps
// this value for the episode. Pure.
#pragma once

#include <vector>

#include "scenario/scenario.h"
#include "sim/vehicle_state.h"

namespace parkrl {

// `scenario` with the vehicles of `traffic` (the world's, now) that stand
// in a space as parked cars, and no moving traffic.
Scenario with_standing_traffic(const Scenario& scenario, const std::vector<TrafficNow>& traffic);

}  // namespace parkrl
