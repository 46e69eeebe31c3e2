// The four observation layouts and their bounds. Pure functions, thread-safe.
//
// rarlap (the paper's eq. 1, docs/rarlap/paper.md): agent position (x, y, height),
//   target position (x, y, height), the ray ranges (m, from each ray's
//   origin), the distance to the target (m); heights are 0 in parkrl's 2-D
//   ground frame, kept so the layout has the paper's size (17 for 10 rays).
// ego: target offset in the car frame / max_target_distance_m (2, clipped),
//   cos and sin of the heading error, speed / max speed, steering / max
//   steering, ray ranges / max range (N), previous action (A); all in [-1, 1].
// guided: ego, then the route (RouteGuide::write_features, 30 floats in
//   [-1, 1]): route found (+-1); gear of the segment driven (+-1, 0 when
//   done); last segment (+-1); slot-margin stretch within 1.5 m (+-1);
//   distance to the segment's end / 5 m and / 0.5 m; then for the route poses 0, 0.5,
//   1, 2, 3 and 4.5 m ahead along the segment: x / 5 m, y / 5 m in the
//   rear axle's frame, cos and sin of their heading relative to the car's.
//   build_observation writes the ego part; the env appends the route.
// slot: ego, then the target slot's four corners (x, y) in the car's
//   body frame / 10 m, clipped to [-1, 1], in the order front-left,
//   rear-left, rear-right, front-right of the slot facing in
//   (slot_facing_in): the slot's position, size and axis at the scale of a
//   manoeuvre, from the map;
//   then the car's own memory, the pose it last stood still at, in the body
//   frame (x / 10 m, y / 10 m, cos and sin of its heading relative to the
//   car's). No planner (the planner-free parker, docs/planner_free_parker.md).
#pragma once

#include <vector>

#include "env/env_config.h"
#include "scenario/scenario.h"
#include "scenario/vehicle_params.h"
#include "sim/scan.h"
#include "sim/vehicle_state.h"

namespace parkrl {

// The slot layout's features after the ego part: corners and the last stop.
constexpr int kSlotFeatureCount = 12;

int observation_size(ObservationKind kind, int ray_count, int action_size);
void observation_bounds(ObservationKind kind, int ray_count, int action_size, double max_range_m,
                        std::vector<float>* low, std::vector<float>* high);

struct ObservationInput {
  const VehicleState* state;
  const ScenarioTarget* target;
  const Scan* scan;
  const VehicleParams* vehicle;
  const EnvConfig* config;
  const double* previous_action;  // action_size values
  int action_size;
  const Pose2* last_stop = nullptr;  // slot: where the car last stood still
};

// The target slot with its heading turned to face into it: a bay's (or an
// angled stall's) from its aisle end inwards, a parallel slot's along the
// first goal heading (its lane's direction). SUMO's spaces point either way
// (a bay lot's into the bay, an angled or street lot's out of it), and the
// slot layout lists the corners in the box's order, so without this the
// same slot reads as two different inputs.
OrientedBox slot_facing_in(const ScenarioTarget& target);

// Writes observation_size() floats to `out`.
void build_observation(ObservationKind kind, const ObservationInput& in, float* out);

// The target slot's pose in the car frame: (dx, dy) and the heading error
// to the nearest accepted goal heading (goal - car, wrapped).
struct TargetInCarFrame {
  Vec2 offset_m;
  double heading_error_rad;
};
TargetInCarFrame target_in_car_frame(const Pose2& car, const ScenarioTarget& target);

}  // namespace parkrl
