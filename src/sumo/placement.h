// Where SUMO 1.15 puts parking spaces. Measured against libsumo 1.15 (see
// tests/sumo/sumo_oracle_test.cpp, which checks every shipped lot) because
// SUMO's documentation does not give the formulas. Thread-safe.
#pragma once

#include <vector>

#include "sumo/lot.h"

namespace parkrl {

// The footprint of the car SUMO parks in a <space x y angle>: SUMO puts the
// car's front at (x, y) with heading (angle - 90) degrees (counter-clockwise
// from +X); the car extends `length` behind it.
OrientedBox space_footprint(const Vec2& sumo_xy_m, double sumo_angle_deg, double width_m, double length_m);

// The inverse: SUMO's x, y and angle for a footprint.
struct SumoSpace {
  Vec2 xy_m = Vec2::Zero();
  double angle_deg = 0.0;
};
SumoSpace footprint_to_space(const OrientedBox& footprint);

// The roadsideCapacity spaces of an area on its lane, in SUMO's order.
std::vector<OrientedBox> roadside_footprints(const ParkingAreaSpec& area, const LaneSpec& lane);

}  // namespace parkrl
