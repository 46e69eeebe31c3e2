// Moving traffic from a real SUMO run: vehicles depart onto the lot's
// lanes where and when they are told, SUMO drives them (car following,
// lane speeds) and walks its pedestrians (the striping model, without
// dawdling), and their poses are recorded at a fixed period. Runs under
// the libsumo lock that occupancy_sim.h describes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sumo/lot.h"
#include "sumo/traffic_track.h"

namespace parkrl {

// One vehicle to insert: on the first lane of `edge_id`, at depart_pos_m
// along it (its front bumper), at depart_s, at the lane's speed (standing,
// with depart_standing: a car that has just pulled out of a space). With
// stop_pos_m >= 0 it stops there for stop_s and then leaves the net: a car
// that turns into a space (SUMO's part of it; parkrl drives the turn).
struct TrafficDeparture {
  std::string edge_id;
  double depart_s = 0.0;
  double depart_pos_m = 0.0;
  double length_m = 4.6;
  double width_m = 1.85;
  double max_speed_m_s = 8.0;  // SUMO's desired speed is the lower of this and the lane's
  bool depart_standing = false;
  double stop_pos_m = -1.0;
  double stop_s = 0.0;
  // A pedestrian instead (length_m x width_m its footprint, max_speed_m_s
  // its walking speed): from depart_pos_m along the lane to walk_to_pos_m,
  // either way round; depart_standing and the stop do not apply.
  bool pedestrian = false;
  double walk_to_pos_m = 0.0;
};

struct TrafficRun {
  double horizon_s = 60.0;  // recorded from 0 to here
  double period_s = 0.1;    // SUMO's step length, and the tracks' period
};

// The tracks of every departure that SUMO inserted, in the order of
// `departures` (a vehicle SUMO could not insert at its departure time,
// because another stands there, has no track). The pose after SUMO's step
// from t to t + period is recorded at t, so that a vehicle departing at 0
// stands at its departure point at time 0. InputError when SUMO refuses
// the lot's files or a departure.
ScenarioTraffic simulate_traffic(const LotSpec& lot, const std::vector<TrafficDeparture>& departures,
                                 const TrafficRun& run, uint64_t seed);

}  // namespace parkrl
