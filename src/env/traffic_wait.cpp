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

std::vector<MovingObstacle> traffic_obstacles(const ParkingEnv& env, const TrafficYieldConfig& config) {
  std::vector<MovingObstacle> moving;
  for (const TrafficNow& v : env.world().traffic()) {
    if (v.present) moving.push_back(yield_obstacle(v, config));
  }
  return moving;
}

YieldAdvice traffic_advice(const ParkingEnv& env, const PathTracker& route, double speed_m_s,
                           const TrafficYieldConfig& config) {
  if (env.world().scenario().traffic.empty()) return YieldAdvice::kDriveOn;
  const VehicleParams& car = env.vehicle();
  const Pose2 now = env.world().state().pose;
  const auto footprint = [&](const Pose2& centre) {
    return OrientedBox{centre.position(), centre.heading_rad, car.length_m, car.width_m};
  };
  const double v = std::max(std::abs(speed_m_s), config.min_speed_m_s);
  const std::vector<double> segments_m = route.segment_lengths_ahead_m();
  // Along the route from the car as it stands now (distance 0: where it is).
  const FootprintAt driving_at = [&](double t_s) {
    const double distance_m = config.through_cusps ? route_distance_m(t_s, v, segments_m, config.cusp_pause_s) : v * t_s;
    if (distance_m <= 0.0) return footprint(now);
    const Pose2 rear = config.through_cusps ? route.rear_beyond(distance_m) : route.rear_ahead(distance_m);
    return footprint(body_centre_pose(rear, car.wheelbase_m));
  };
  return advise_yield_at(driving_at, footprint(now), traffic_obstacles(env, config), config);
}

bool must_wait_for_traffic(const ParkingEnv& env, const PathTracker& route, double speed_m_s,
                           const TrafficYieldConfig& config) {
  return traffic_advice(env, route, speed_m_s, config) == YieldAdvice::kWait;
}

}  // namespace parkrl
