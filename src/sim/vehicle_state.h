// What goes into and comes out of the simulated car each step.
#pragma once

#include <array>

#include "core/geometry.h"

namespace parkrl {

enum class Gear { kForward, kReverse };
const char* to_string(Gear g);

enum class DriveMode {
  kSpeed,   // wheel-speed controller towards `speed_m_s`, limited by the drive torque
  kTorque,  // `torque_n_m` on each driven wheel, signed (negative reverses)
};

struct VehicleControl {
  double steer_rad = 0.0;  // single-track steering target; the actuator is rate-limited
  DriveMode mode = DriveMode::kSpeed;
  double speed_m_s = 0.0;   // signed target; negative engages reverse
  double torque_n_m = 0.0;  // kTorque only
  double brake = 0.0;       // 0..1 of the brake torque, on all wheels; overrides the drive
};

// Wheel order everywhere: front-left, front-right, rear-left, rear-right.
enum WheelIndex { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

struct VehicleState {
  Pose2 pose;                                  // body centre on the ground, heading of the car's +x
  Vec2 velocity_m_s = Vec2::Zero();            // of the body centre, ground frame
  double speed_m_s = 0.0;                      // signed, along the heading
  double yaw_rate_rad_s = 0.0;                 // counter-clockwise positive
  double steer_rad = 0.0;                      // actuator state (single-track angle)
  Gear gear = Gear::kForward;
  std::array<bool, 4> wheel_contact{};         // touching the ground
  OrientedBox footprint;                       // the body's outline on the ground
};

// A vehicle of the scenario's moving traffic as it is now (World::traffic()).
struct TrafficNow {
  bool present = false;              // in the lot
  OrientedBox box;                   // its footprint, while present
  Vec2 velocity_m_s = Vec2::Zero();  // ground frame; zero while it holds
  // Where on its recorded track it is: the world's time, less what it has
  // held for (ScenarioTraffic::holds_for_car).
  double track_time_s = 0.0;
};

}  // namespace parkrl
