#include "env/traffic_wait.h"

#include <algorithm>
#include <vector>

#include "env/standing_traffic.h"
#include "plan/rear_axle.h"

namespace parkrl {

MovingObstacle yield_obstacle(const TrafficNow& vehicle, const TrafficYieldConfig& config) {
  constexpr double kStandingClearanceM = 0.05;
  OrientedBox box = vehicle.box;
  if (stands(vehicle)) {
    const double shrink_m = 2.0 * std::max(0.0, config.clearance_m - kStandingClearanceM);
    box.length_m = std::max(0.01, box.length_m - shrink_m);
    box.width_m = std::max(0.01, box.width_m - shrink_m);
  }
  return {box, vehicle.velocity_m_s};
}

bool must_wait_for_traffic(const ParkingEnv& env, const PathTracker& route, double speed_m_s,
                           const TrafficYieldConfig& config) {
  if (env.world().scenario().traffic.empty()) return false;
  std::vector<MovingObstacle> moving;
  for (const TrafficNow& v : env.world().traffic()) {
    if (v.present) moving.push_back(yield_obstacle(v, config));
  }
  const VehicleParams& car = env.vehicle();
  const Pose2 now = env.world().state().pose;
  // Along the route from the car as it stands now (distance 0: where it is).
  const FootprintAlong along = [&](double distance_m) {
    const Pose2 centre = distance_m <= 0.0 ? now : body_centre_pose(route.rear_ahead(distance_m), car.wheelbase_m);
    return OrientedBox{centre.position(), centre.heading_rad, car.length_m, car.width_m};
  };
  return must_yield(along, speed_m_s, moving, config);
}

}  // namespace parkrl
