// Getting out of a moving vehicle's way: where the speed planning finds
// that the car would be met by a vehicle whether it drives on along its
// route or stands (plan/traffic_yield.h, YieldAdvice::kEvade), a short
// drive off the route, one arc in either gear, to a pose where standing is
// clear of every vehicle's prediction. The route is planned again from
// there. No packaged planner answers "which nearby pose is out of the way
// of these predicted boxes", so the candidates are a small hand-written
// fan of arcs, checked against the statics (FootprintChecker) and the
// prediction. Pure.
#pragma once

#include <optional>
#include <vector>

#include "plan/footprint_checker.h"
#include "plan/reeds_shepp.h"
#include "plan/traffic_yield.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

struct TrafficEscapeConfig {
  double speed_m_s = 1.0;        // assumed along the escape, either gear
  double start_delay_s = 0.5;    // standing first: the wheels turn to the arc's angle
  double brake_m_s2 = 3.0;       // a moving car first stops along the arc it drives
  // Kept to the statics along the arc: more than the planner's margin, as
  // the car drives it from where it stops, with the wheels still turning.
  double statics_margin_m = 0.3;
  std::vector<double> lengths_m = {1.0, 2.0, 3.0, 4.0, 5.0};  // shortest first
  std::vector<double> steer_fractions = {0.0, 0.5, -0.5, 1.0, -1.0};  // of the car's lock
  double step_m = 0.1;           // between the escape's poses
};

// The shortest escape for the car at the body-centre pose `centre`, moving
// at `speed_m_s` (signed) with the wheels at `steer_rad`: it first stops on
// the arc it drives, then drives the escape, and stands at its end; the
// escape keeps clear of `statics` (built with config.statics_margin_m) and,
// all that time, of `obstacles` (within yield.clearance_m, over
// yield.standing_horizon_s). Body-centre poses with gears, from where the
// car stops; none when no candidate is clear.
std::optional<std::vector<GearPose>> escape_path(const Pose2& centre, double speed_m_s, double steer_rad,
                                                 const VehicleParams& vehicle,
                                                 const FootprintChecker& statics,
                                                 const std::vector<MovingObstacle>& obstacles,
                                                 const TrafficYieldConfig& yield, const TrafficEscapeConfig& config = {});

}  // namespace parkrl
