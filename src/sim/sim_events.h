// SimEvents: what happened in the last World::step, and where the car stands
// against the target slot. Computed by World after every step.
#pragma once

namespace parkrl {

struct SimEvents {
  // Contact of the car's body with a static obstacle: walls, curbs, pillars,
  // parked cars. Index into Scenario::statics (the lowest one touched).
  // `collision` is any contact, static or moving.
  bool collision = false;
  int collision_static = -1;
  // Contact with a moving vehicle (Scenario::traffic): index into its
  // vehicles (the lowest one touched).
  bool collision_moving = false;
  int collision_vehicle = -1;
  bool out_of_bounds = false;      // a footprint corner outside Scenario::bounds
  bool milestone_reached = false;  // the footprint came within the milestone radius; sticky since reset
  bool trigger_touched = false;    // the paper's success: footprint overlaps the trigger
  bool parked = false;             // strict: inside, aligned and stopped (ParkingCriteria)
  double inside_fraction = 0.0;    // share of the footprint inside the target slot
  double position_error_m = 0.0;   // body centre to slot centre
  double heading_error_rad = 0.0;  // to the nearest accepted heading, in [0, pi]
};

}  // namespace parkrl
