// Where and when a scenario's moving vehicles enter the lot (docs/traffic.md).
// Internal to src/scenario: the generator's traffic stage.
#pragma once

#include <vector>

#include "core/rng.h"
#include "scenario/scenario.h"
#include "scenario/spec.h"
#include "sumo/traffic_sim.h"

namespace parkrl {

// spec.vehicles departures, each on a lane drawn uniformly. SUMO's vehicles
// do not see the car, so one drawn onto the car's own lane departs at time
// 0, at least ahead_gap_m ahead of the car's front, and drives away from
// it (none is placed when the lane has no room there); one on any other
// lane enters at the lane's start at a time drawn from departures_s, unless
// that start is within entry_clearance_m of the car's start or its target.
// Sizes are drawn from `cars`, speeds from spec.speed_m_s.
std::vector<TrafficDeparture> draw_traffic_departures(const Scenario& scenario, const TrafficSpec& spec,
                                                      const ParkedCarSpec& cars, Rng& rng);

// spec.pedestrians departures appended to `out`, each on a lane drawn
// uniformly, all at time 0 so that the car can see them from its start.
// One on the car's own lane starts at least pedestrian_clearance_m ahead of
// the car's front and walks on away from it, to the lane's end; one on any
// other lane starts at a drawn point at least pedestrian_clearance_m from
// the car's start and its target and walks to either end. A pedestrian is
// 0.5 m x 0.6 m (a person's depth and shoulders, SUMO's own pedestrian
// being 0.2 m x 0.5 m: the rays would miss that between them); speeds are
// drawn from spec.walking_speed_m_s. Draws nothing, and leaves the stream
// as it was, when spec.pedestrians is [0, 0].
void append_pedestrian_departures(const Scenario& scenario, const TrafficSpec& spec, Rng& rng,
                                  std::vector<TrafficDeparture>* out);

// A lane's arc length along its drawn shape as SUMO's lane position.
double to_sumo_pos_m(const ScenarioLane& lane, double s_m);

// Whether a vehicle length_m long that enters `lane` at its start is at
// least clearance_m from the car's start and its target's centre.
bool enters_clear_of_car(const Scenario& sc, const ScenarioLane& lane, double length_m, double clearance_m);

// The lane the car starts in: the nearest whose direction is within 90
// degrees of the car's heading, when the car stands within it; else nullptr.
const ScenarioLane* start_lane(const Scenario& scenario);

}  // namespace parkrl
