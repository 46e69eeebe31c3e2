// The target slot's back edge from the map, drawn into a scan as a curb.
// Roadside spaces from SUMO (generateParkingAreas.py) have nothing behind
// them, while the template streets have a curb on that edge, which the
// low rays see and at which the action mask stops the car; a policy that
// learnt on the templates reverses on past the edge of a curbless street.
// With EnvConfig::map_slot_edge the edge (1 m longer at either end) counts
// as a hit for every ray mounted below curb height. Pure.
#pragma once

#include <array>

#include "env/env_config.h"
#include "scenario/ray_layout.h"
#include "scenario/scenario.h"
#include "sim/scan.h"

namespace parkrl {

// How much longer than the slot the drawn edge is, at either end.
inline constexpr double kMapSlotEdgeExtend_m = 1.0;

// The side of the slot's box furthest in from its aisle end, as two
// corners (world frame), lengthened by `extend_m` at either end.
std::array<Vec2, 2> slot_back_edge(const ScenarioTarget& target, double extend_m);

// Whether an env with `config` draws the edge for `target`: with
// EnvConfig::map_slot_edge, at a parallel slot (behind a bay there may be room).
bool draws_map_slot_edge(const EnvConfig& config, const ScenarioTarget& target);

// The curb the drawn edge stands for, as a static: 0.3 m deep beyond the
// edge (as the template's), for checks against the map such as the shot's.
StaticBox map_slot_edge_curb(const ScenarioTarget& target);

// Shortens each ray of `scan` (taken with `layout` from the body pose `body`,
// world frame) that meets the slot's back edge before its own hit, when the
// layout is mounted at or below `curb_height_m`; such a ray's hit_static
// becomes Scan::kMapLine.
void draw_slot_back_edge(const ScenarioTarget& target, const Pose2& body, const RayLayout& layout,
                         double curb_height_m, Scan* scan);

}  // namespace parkrl
