// Scenes and planner settings shared by the planning tests
// (tests/plan/): a parallel street with a slot of a chosen length, and
// searches bounded by expansions alone, or with a slot clearance no slot
// can give.
#pragma once

#include "plan/planner_config.h"
#include "scenario/scenario.h"
#include "scenario/vehicle_presets.h"

namespace parkrl::test {

inline const VehicleParams kCar = vehicle_preset("passenger", "test");

// A street along +x: curb and wall, two parked cars `gap_m` apart on the
// south side, the target slot between them, the car on the lane behind.
inline Scenario parallel_street(double gap_m) {
  Scenario sc;
  sc.bounds.min_m = {-25.0, -3.6};
  sc.bounds.max_m = {25.0, 6.0};
  sc.statics.push_back({"curb", StaticKind::kCurb, {{0.0, -3.35}, 0.0, 50.0, 0.3}});
  sc.statics.push_back({"wall", StaticKind::kWall, {{0.0, 5.85}, 0.0, 50.0, 0.3}});
  const double car_x = 0.5 * gap_m + 2.3;
  sc.statics.push_back({"rear car", StaticKind::kParkedCar, {{-car_x, -2.1}, 0.0, 4.6, 1.8}});
  sc.statics.push_back({"front car", StaticKind::kParkedCar, {{car_x, -2.1}, 0.0, 4.6, 1.8}});
  ScenarioSlot slot{"street/0", "street", "lane", {{0.0, -2.1}, 0.0, gap_m - 0.05, 2.2}, false};
  sc.slots.push_back(slot);
  sc.target.slot = 0;
  sc.target.box = slot.box;
  sc.target.goal_headings_rad = {0.0};
  sc.target.aisle_end_m = {0.0, -1.0};
  sc.start = {-12.0, 0.6, 0.0};
  sc.vehicle = {"passenger", kCar.length_m, kCar.width_m};
  return sc;
}

// A clearance in the slot wider than the slot leaves the goal blocked.
inline PlannerConfig blocked_in_the_slot() {
  PlannerConfig c;
  c.margin_m = c.slot_margin_m = c.last_resort_slot_margin_m = 0.5;
  c.max_time_s = 30.0;
  return c;
}

inline PlannerConfig by_expansions() {
  PlannerConfig c;
  c.max_time_s = 30.0;  // the expansion limit decides, not the machine's speed
  return c;
}

}  // namespace parkrl::test
