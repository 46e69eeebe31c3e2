// Whether a car that drives a planned route should wait for the env's moving
// traffic before it drives on: the env's vehicles as they are now (World::
// traffic(), present ones only) against the car's footprints along its
// route ahead (plan/traffic_yield.h). Shared by the planner controller and
// the shot assist. Pure.
#pragma once

#include "env/parking_env.h"
#include "plan/path_tracker.h"
#include "plan/traffic_yield.h"

#include <vector>

namespace parkrl {

// A present vehicle as the speed planning sees it. One that stands (a car
// parked before it pulls out, one queued) is passed as closely as a parked
// car: its box shrunk so that config.clearance_m keeps 0.05 m to it (the
// planner's slot margin). At clearance_m, a car standing beside the target
// slot would hold the car at the slot's mouth until it left.
MovingObstacle yield_obstacle(const TrafficNow& vehicle, const TrafficYieldConfig& config);

// The present vehicles as the speed planning sees them (yield_obstacle).
std::vector<MovingObstacle> traffic_obstacles(const ParkingEnv& env, const TrafficYieldConfig& config);

// The speed planning's advice for the car driving on along `route` now:
// kDriveOn on a lot without traffic. `speed_m_s`: the command's (signed).
YieldAdvice traffic_advice(const ParkingEnv& env, const PathTracker& route, double speed_m_s,
                           const TrafficYieldConfig& config);

// traffic_advice() == kWait.
bool must_wait_for_traffic(const ParkingEnv& env, const PathTracker& route, double speed_m_s,
                           const TrafficYieldConfig& config);

}  // namespace parkrl
