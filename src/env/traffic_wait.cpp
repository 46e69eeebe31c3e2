#include "env/traffic_wait.h"

#include <vector>

#include "plan/rear_axle.h"

namespace parkrl {

bool must_wait_for_traffic(const ParkingEnv& env, const PathTracker& route, double speed_m_s,
                           const TrafficYieldConfig& config) {
  if (env.world().scenario().traffic.empty()) return false;
  std::vector<MovingObstacle> moving;
  for (const TrafficNow& v : env.world().traffic()) {
    if (v.present) moving.push_back({v.box, v.velocity_m_s});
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
