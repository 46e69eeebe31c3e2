// Speed planning against moving traffic: before the car drives on along its
// route, its footprints over the next seconds are checked against each
// moving vehicle's, predicted at constant velocity from where it is now
// (what a tracker of the other cars would estimate; the recorded future is
// not used). When driving on would meet one and standing would not, the
// car waits; when standing would be met as well, it gets out of the way
// (plan/traffic_escape.h) or drives on (docs/traffic.md). Pure functions.
#pragma once

#include <functional>
#include <vector>

#include "core/geometry.h"

namespace parkrl {

struct MovingObstacle {
  OrientedBox box;                    // now
  Vec2 velocity_m_s = Vec2::Zero();   // ground frame
};

struct TrafficYieldConfig {
  double horizon_s = 10.0;   // how far ahead the conflict is looked for
  double sample_s = 0.25;    // between predicted instants
  double clearance_m = 0.5;  // closer than this is a conflict
  double min_speed_m_s = 0.5;  // the car's speed along its route at least this in the prediction
  // How far ahead the car standing where it is is looked at: longer than
  // the route's horizon, so that a vehicle coming down the car's own lane
  // is not waited for until it is too close to get out of its way.
  double standing_horizon_s = 20.0;
  // The car's route is predicted past its cusps, with this pause at each
  // (braking, the wheels turned for the next segment); off: the car is
  // predicted to stand at the end of its current segment, so that a
  // stream of vehicles past a cusp in a lane holds it for good.
  bool through_cusps = true;
  double cusp_pause_s = 2.0;
};

// The car's footprint after driving `distance_m` along its route (clamped
// by the caller to where the route's current segment ends).
using FootprintAlong = std::function<OrientedBox(double distance_m)>;
// The car's footprint `t_s` from now.
using FootprintAt = std::function<OrientedBox(double t_s)>;

enum class YieldAdvice {
  kDriveOn,  // driving on meets no one within the horizon
  kWait,     // driving on would meet a vehicle; standing where it is would not
  kEvade,    // both would: standing is no way out
};

// The first predicted instant, within `horizon_s`, at which the car's
// footprint `car_at(t_s)` comes within `clearance_m` of an obstacle;
// infinity when none does.
double first_conflict_s(const FootprintAt& car_at, const std::vector<MovingObstacle>& obstacles,
                        double horizon_s, double sample_s, double clearance_m);

// How far along its route the car has driven after `t_s` at `speed_m_s`
// (> 0), with `cusp_pause_s` standing between consecutive lengths of
// `segments_m` (the current segment's rest first); at most their sum.
double route_distance_m(double t_s, double speed_m_s, const std::vector<double>& segments_m, double cusp_pause_s);

// The car, driving on at `speed_m_s` (its magnitude, at least
// min_speed_m_s), against the car standing at distance 0 (over the standing
// horizon), each within clearance_m of an obstacle or not.
YieldAdvice advise_yield(const FootprintAlong& footprint_along, double speed_m_s,
                         const std::vector<MovingObstacle>& obstacles, const TrafficYieldConfig& config = {});

// The same for a car whose footprint driving on is `driving_at` and standing is `standing`.
YieldAdvice advise_yield_at(const FootprintAt& driving_at, const OrientedBox& standing,
                            const std::vector<MovingObstacle>& obstacles, const TrafficYieldConfig& config = {});

// advise_yield() == kWait.
bool must_yield(const FootprintAlong& footprint_along, double speed_m_s, const std::vector<MovingObstacle>& obstacles,
                const TrafficYieldConfig& config = {});

}  // namespace parkrl
