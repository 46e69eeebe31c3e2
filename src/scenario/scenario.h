// Scenario: one generated parking problem, an immutable value (spec -> generate()
// -> value, docs/architecture.md). Everything the simulator, environment and
// renderer need, and nothing of YAML, SUMO or ODE. Thread-safe to share.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenario/parking_direction.h"
#include "sumo/lot.h"
#include "sumo/traffic_track.h"

namespace parkrl {

struct ScenarioLane {
  std::string id;
  std::string edge_id;
  double width_m = 3.2;
  double length_m = 0.0;  // SUMO's lane length
  Polyline shape_m;
};

struct ScenarioSlot {
  std::string id;
  std::string area_id;
  std::string lane_id;
  OrientedBox box;        // heading: SUMO's parked-car heading
  bool occupied = false;
};

// The id of the static parked car that stands in the slot `slot_id`.
inline std::string parked_car_id(const std::string& slot_id) { return "car:" + slot_id; }

struct ScenarioTarget {
  int slot = -1;                         // index into Scenario::slots
  OrientedBox box;                       // the slot
  std::vector<double> goal_headings_rad; // accepted final headings (1 or 2)
  Vec2 aisle_end_m = Vec2::Zero();       // middle of the slot edge that faces the aisle
};

// True when the target's aisle end lies on a long side of its box: a
// parallel slot, entered from its side; false for a bay or a stall.
inline bool is_parallel_slot(const ScenarioTarget& target) {
  const Vec2 h = heading_dir(target.box.heading_rad);
  const Vec2 in = target.box.centre_m - target.aisle_end_m;
  return std::abs(in.dot(h)) < std::abs(in.dot(Vec2(-h.y(), h.x())));
}

struct VehicleDims {
  std::string preset;
  double length_m = 4.6;
  double width_m = 1.9;
  bool operator==(const VehicleDims&) const = default;
};

struct Scenario {
  // Provenance: how to make it again.
  std::string spec_name;
  std::string lot_name;
  std::string net_file;
  uint64_t seed = 0;
  int attempt = 0;  // redraws the generator needed

  Bounds2 bounds;
  std::vector<ScenarioLane> lanes;
  std::vector<ScenarioSlot> slots;
  std::vector<StaticBox> statics;  // walls, curbs, pillars, parked cars
  ScenarioTarget target;
  Pose2 start;
  Vec2 milestone_m = Vec2::Zero();
  double milestone_radius_m = 1.0;
  VehicleDims vehicle;
  std::string sensor;
  ParkingDirection direction = ParkingDirection::kForward;
  // Moving vehicles (docs/traffic.md); empty for a static lot.
  ScenarioTraffic traffic;
};

}  // namespace parkrl
