// SimConfig: the physics and event settings of a World (a definition struct,
// docs/architecture.md). Plain
// data with defaults; the environment's YAML sets it.
#pragma once

namespace parkrl {

// When the car counts as parked (HOPE's 95 % overlap, docs/peers.md) and the size
// of the paper's destination trigger (docs/rarlap/paper.md).
struct ParkingCriteria {
  double min_inside_fraction = 0.95;   // share of the footprint inside the slot
  double max_heading_error_deg = 5.0;  // to the nearest accepted heading
  double max_speed_m_s = 0.1;
  double trigger_size_m = 0.4;  // the paper's square trigger at the slot centre
};

struct SimConfig {
  double step_s = 0.02;  // one World::step
  int substeps = 1;      // ODE steps per World::step, each step_s / substeps
  double gravity_m_s2 = 9.81;
  // Contact springs, turned into dt-consistent ERP/CFM (docs/toolchain.md).
  double tyre_stiffness_n_m = 5.0e5;
  double tyre_damping_n_s_m = 2.0e4;
  double obstacle_stiffness_n_m = 1.0e6;
  double obstacle_damping_n_s_m = 5.0e4;
  double obstacle_friction = 0.5;  // body panel on a wall or another car
  // Heights of the static boxes: the scenario is 2-D.
  double wall_height_m = 2.0;
  double parked_car_height_m = 1.5;
  double pillar_height_m = 2.5;
  double curb_height_m = 0.15;
  // The body's collision box reaches down to here (above the ground), below
  // the curbs: touching a curb is a collision, as in 2-D planners (HOPE).
  double body_collision_bottom_m = 0.05;
  ParkingCriteria parking;
};

}  // namespace parkrl
