#include "plan/traffic_escape.h"

#include <algorithm>
#include <cmath>

#include "plan/rear_axle.h"

namespace parkrl {

namespace {

// The arc's body-centre poses, `step_m` apart, from `centre` over `length_m`
// in `gear` at curvature `kappa_per_m`.
std::vector<GearPose> arc_poses(const Pose2& centre, double wheelbase_m, double kappa_per_m, int gear, double length_m,
                                double step_m) {
  const Pose2 rear = rear_axle_pose(centre, wheelbase_m);
  const int steps = std::max(1, static_cast<int>(std::ceil(length_m / step_m)));
  std::vector<GearPose> poses;
  poses.reserve(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    const double d = gear * length_m * k / steps;
    poses.push_back({body_centre_pose(arc_advance(rear, kappa_per_m, d), wheelbase_m), gear});
  }
  return poses;
}

bool clear_of_statics(const std::vector<GearPose>& poses, const FootprintChecker& statics) {
  return std::all_of(poses.begin(), poses.end(), [&](const GearPose& p) { return statics.free(p.pose); });
}

}  // namespace

std::optional<std::vector<GearPose>> escape_path(const Pose2& centre, double speed_m_s, double steer_rad,
                                                 const VehicleParams& vehicle, const FootprintChecker& statics,
                                                 const std::vector<MovingObstacle>& obstacles,
                                                 const TrafficYieldConfig& yield, const TrafficEscapeConfig& config) {
  const double max_kappa_per_m = std::tan(vehicle.max_steer_rad) / vehicle.wheelbase_m;
  // Braking: the car stops braking_m further on, after braking_s.
  const double braking_s = std::abs(speed_m_s) / config.brake_m_s2;
  const double braking_m = 0.5 * std::abs(speed_m_s) * braking_s;
  const std::vector<GearPose> stopping = arc_poses(centre, vehicle.wheelbase_m, std::tan(steer_rad) / vehicle.wheelbase_m,
                                                   speed_m_s < 0.0 ? -1 : 1, braking_m, config.step_m);
  if (!clear_of_statics(stopping, statics)) return std::nullopt;
  const Pose2 stop = stopping.back().pose;
  const auto box_of = [&](const Pose2& p) { return OrientedBox{p.position(), p.heading_rad, vehicle.length_m, vehicle.width_m}; };
  for (double length_m : config.lengths_m) {
    for (double fraction : config.steer_fractions) {
      for (int gear : {1, -1}) {
        std::vector<GearPose> poses = arc_poses(stop, vehicle.wheelbase_m, fraction * max_kappa_per_m, gear,
                                                length_m, config.step_m);
        if (!clear_of_statics(poses, statics)) continue;
        const auto car_at = [&](double t_s) {
          if (t_s < braking_s) {
            const double f = 1.0 - (1.0 - t_s / braking_s) * (1.0 - t_s / braking_s);  // of braking_m
            return box_of(stopping[static_cast<size_t>(f * static_cast<double>(stopping.size() - 1))].pose);
          }
          const double driven_m = std::max(0.0, t_s - braking_s - config.start_delay_s) * config.speed_m_s;
          const size_t k = std::min(poses.size() - 1, static_cast<size_t>(driven_m / length_m * (poses.size() - 1)));
          return box_of(poses[k].pose);
        };
        const double met_s =
            first_conflict_s(car_at, obstacles, yield.standing_horizon_s, yield.sample_s, yield.clearance_m);
        if (!std::isfinite(met_s)) return poses;
      }
    }
  }
  return std::nullopt;
}

}  // namespace parkrl
