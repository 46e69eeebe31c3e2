// Ackermann steering geometry: the front wheels' angles for a single-track
// ("bicycle") steering angle, so that both wheels roll about one centre on
// the rear axle's line. Pure functions, thread-safe.
#pragma once

namespace parkrl {

struct FrontWheelAngles {
  double left_rad = 0.0;
  double right_rad = 0.0;
};

// `steer_rad` > 0 turns left (counter-clockwise). The turning radius of the
// rear axle centre is wheelbase / tan(steer).
FrontWheelAngles ackermann_angles(double steer_rad, double wheelbase_m, double track_m);

// Radius of the circle the rear axle centre follows (infinite for 0).
double rear_axle_turn_radius_m(double steer_rad, double wheelbase_m);

}  // namespace parkrl
