// Small hand-built scenes shared by the sim tests and benchmarks (shared scenes,
// docs/architecture.md): an empty lot, and boxes placed where a test needs them.
#pragma once

#include "scenario/scenario.h"

namespace parkrl::test {

// An empty square lot of half-size `half_m` around the origin, with the
// target slot 2.5 x 5 m at (0, -8) facing +y and the milestone far away.
inline Scenario empty_scene(double half_m = 200.0) {
  Scenario sc;
  sc.spec_name = "test";
  sc.bounds = {{-half_m, -half_m}, {half_m, half_m}};
  sc.target.slot = 0;
  sc.target.box = {{0.0, -8.0}, kPi / 2, 5.0, 2.5};
  sc.target.goal_headings_rad = {kPi / 2};
  sc.milestone_m = {1000.0, 1000.0};
  sc.milestone_radius_m = 1.0;
  sc.start = {0.0, 0.0, 0.0};
  sc.vehicle = {"passenger", 4.6, 1.9};
  sc.sensor = "rarlap";
  sc.direction = ParkingDirection::kForward;
  return sc;
}

inline StaticBox wall_box(const std::string& id, Vec2 centre_m, double heading_rad, double length_m, double width_m) {
  return {id, StaticKind::kWall, {centre_m, heading_rad, length_m, width_m}};
}

}  // namespace parkrl::test
