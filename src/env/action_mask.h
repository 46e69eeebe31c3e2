// HOPE's action mask, from the sensed rays alone (no map, no planner): how far
// the car can drive along the arc of a steering angle before its footprint,
// inflated by a margin, comes too close to a sensed hit, and the command
// that this leaves. HOPE scores 42 discrete arcs this way (21 steering
// angles, two gears; docs/peers.md) and picks a feasible one; parkrl's
// actions are continuous, so the mask caps the commanded arc's speed and,
// with `redirect`, replaces a blocked arc by the nearest free one. The
// obstacles come from the rays alone; only the margin may depend on the
// map's target slot (mask_near_slot: a tighter one there, as the planner
// keeps). No planner. Pure; thread-safe.
#pragma once

#include "core/geometry.h"
#include "env/env_config.h"
#include "scenario/scenario.h"
#include "scenario/ray_layout.h"
#include "scenario/vehicle_params.h"
#include "sim/scan.h"
#include "sim/vehicle_state.h"

namespace parkrl {

// The arc length (m, in [0, horizon_m]) that the rear axle can travel with
// the single-track angle `steer_rad`, forwards (direction > 0) or backwards
// (direction < 0), before the footprint's clearance to the scan's hits (in
// the car frame, the body centre at the origin) falls below the margin, or
// below the clearance it starts with when that is already smaller (so a car
// close to an obstacle may still drive away from it or along it). Rays that
// hit nothing do not count.
double free_travel_m(const Scan& scan, const VehicleParams& vehicle, double steer_rad, double direction,
                     const ActionMaskConfig& mask);

// The mask's settings at the car's body pose (world frame): its margin is
// slot_margin_m when that is set, the body centre lies within
// slot_within_m of the target slot's box (world frame) and, with
// slot_margin_parallel_only, the slot is a parallel one; else margin_m.
// There, slot_speed_margin_s (when set) replaces speed_margin_s.
ActionMaskConfig mask_near_slot(const ActionMaskConfig& mask, const ScenarioTarget& target, const Pose2& body);

// The mask's margin for a car at `speed_m_s`: margin_m plus speed_margin_s
// times the speed's magnitude.
double margin_at_speed_m(const ActionMaskConfig& mask, double speed_m_s);

struct MaskedCommand {
  double steer_rad = 0.0;
  double speed_m_s = 0.0;  // signed; 0: a stop
  bool redirected = false;  // another arc than the commanded one
};

// What the mask makes of the command (steer_rad, speed_m_s) with the car at
// (current_steer_rad, current_speed_m_s). The free travel of an arc is the
// lesser of the actuator's current angle's arc and the commanded one's (the
// wheels take time to turn). The speed keeps its sign and is capped at
// sqrt(2 brake (free - |current speed| period)); below 0.05 m/s it is a
// stop. With `redirect`, an arc with less free travel than both
// min_travel_m and what the commanded speed needs to brake becomes the
// nearest free one (the steering's share of full lock apart, a gear change
// counting as 2) at no more than redirect_speed_m_s, or a stop if none is
// free. A stop is always allowed. The margin is mask_at_rest's at the
// current speed (margin_at_speed_m).
MaskedCommand masked_command(const Scan& scan, const VehicleParams& vehicle, const ActionMaskConfig& mask_at_rest,
                             double current_steer_rad, double current_speed_m_s, double steer_rad, double speed_m_s,
                             double period_s);

// masked_command for the car at `now` in `scenario`: the mask's settings
// near its target slot (mask_near_slot), and with mask.lot_bounds the lot's
// bounds drawn into a copy of the scan (taken with `layout`) for the mask
// alone. What the env and `parkrl bench decide` apply to a command.
MaskedCommand mask_command_at(const Scan& scan, const RayLayout& layout, const Scenario& scenario,
                              const VehicleParams& vehicle, const ActionMaskConfig& mask, const VehicleState& now,
                              double steer_rad, double speed_m_s, double period_s);

}  // namespace parkrl
