// Speed planning against moving traffic: before the car drives on along its
// route, its footprints over the next seconds are checked against each
// moving vehicle's, predicted at constant velocity from where it is now
// (what a tracker of the other cars would estimate; the recorded future is
// not used). When driving on would meet one and standing would not, the
// car waits (docs/traffic.md). Pure functions.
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
};

// The car's footprint after driving `distance_m` along its route (clamped
// by the caller to where the route's current segment ends).
using FootprintAlong = std::function<OrientedBox(double distance_m)>;

// Whether to wait: the car, driving on at `speed_m_s` (its magnitude, at
// least min_speed_m_s), comes within clearance_m of an obstacle within the
// horizon, while the car standing at distance 0 would not.
bool must_yield(const FootprintAlong& footprint_along, double speed_m_s, const std::vector<MovingObstacle>& obstacles,
                const TrafficYieldConfig& config = {});

}  // namespace parkrl
