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

// Whether a present vehicle stands: slower than 0.05 m/s (a held one has
// velocity 0). The speed planning passes such a one as a parked car too
// (env/traffic_wait.h).
bool stands(const TrafficNow& vehicle);

// Which standing vehicles become parked cars: those in a space (what a
// route is planned on at a reset), or every one (a replan around a vehicle
// that has stood in the car's way for a while: PlannerDriver).
enum class StandingIn { kSpaces, kAnywhere };

// `scenario` with the vehicles of `traffic` (the world's, now) that stand
// (in a space, or anywhere) as parked cars, and no moving traffic.
Scenario with_standing_traffic(const Scenario& scenario, const std::vector<TrafficNow>& traffic,
                               StandingIn where = StandingIn::kSpaces);

// What to plan on: `scenario` itself on a lot without traffic (no copy),
// else with_standing_traffic() written into *storage, which the caller
// keeps while the route planner holds the reference.
const Scenario& scenario_to_plan_on(const Scenario& scenario, const std::vector<TrafficNow>& traffic,
                                    Scenario* storage);

}  // namespace parkrl
