// Where a car's footprint stands against the target slot: the strict parked
// criterion (HOPE's overlap, docs/peers.md) and the paper's trigger (docs/rarlap/paper.md).
// Pure functions, thread-safe.
#pragma once

#include "core/geometry.h"
#include "scenario/scenario.h"
#include "sim/sim_config.h"

namespace parkrl {

struct ParkingCheck {
  double inside_fraction = 0.0;    // footprint area inside the slot / footprint area
  double position_error_m = 0.0;   // footprint centre to slot centre
  double heading_error_rad = 0.0;  // to the nearest accepted heading, in [0, pi]
  bool trigger_touched = false;
  bool parked = false;
};

ParkingCheck check_parking(const OrientedBox& footprint, double speed_m_s, const ScenarioTarget& target,
                           const ParkingCriteria& criteria);

// Smallest |heading - goal| over the accepted goal headings, in [0, pi]
// (pi when there are none).
double heading_error_rad(double heading_rad, const std::vector<double>& goal_headings_rad);
// goal - heading, wrapped, for the nearest accepted goal heading (0 when there are none).
double signed_heading_error_rad(double heading_rad, const std::vector<double>& goal_headings_rad);

}  // namespace parkrl
