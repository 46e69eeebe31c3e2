// VehicleParams: everything the simulator needs to build the ego car
// (docs/architecture.md: one definition struct, units in the names,
// defaults = a passenger car).
// Plain data; the YAML reader is scenario/vehicle_yaml.h. Thread-safe to share.
#pragma once

#include <string>

namespace parkrl {

enum class DriveAxle { kRear, kFront, kAll };
const char* to_string(DriveAxle v);

struct VehicleParams {
  std::string name = "passenger";
  // Body (the collision box and the footprint).
  double length_m = 4.6;
  double width_m = 1.9;
  double height_m = 1.5;
  double ground_clearance_m = 0.15;  // underside of the body above the ground at rest
  double chassis_mass_kg = 1400.0;
  // Centre of mass above the ground at rest. It sits below the body box's
  // centre (engine, floor pan), which keeps the car from rolling in turns.
  double com_height_m = 0.55;
  // Wheels (spheres) and axles; the wheelbase is centred on the body.
  double wheelbase_m = 2.75;
  double track_m = 1.6;
  double wheel_radius_m = 0.32;
  double wheel_mass_kg = 25.0;
  double tyre_friction = 1.0;  // Coulomb mu, tyre on asphalt
  // Suspension (ODE hinge2 axis 1), per wheel.
  double suspension_stiffness_n_m = 60000.0;
  double suspension_damping_n_s_m = 4000.0;
  // Steering: the single-track ("bicycle") angle; the front wheels get their
  // Ackermann angles from it.
  double max_steer_rad = 0.61;  // 35 deg
  double steer_rate_rad_s = 1.0;
  // Drive and brakes.
  DriveAxle drive = DriveAxle::kRear;
  double max_speed_m_s = 5.0;          // forward speed limit of the speed controller
  double max_reverse_speed_m_s = 2.5;
  double max_drive_torque_n_m = 1200.0;  // per driven wheel
  double max_brake_torque_n_m = 2500.0;  // per wheel
  double rolling_torque_n_m = 5.0;       // per wheel, always on (rolling resistance)

  double mass_kg() const { return chassis_mass_kg + 4.0 * wheel_mass_kg; }
  bool operator==(const VehicleParams&) const = default;
};

}  // namespace parkrl
