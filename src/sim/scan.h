// Scan: one sweep of the range sensor. Ranges are measured from each ray's
// origin; a ray that hits nothing (or drops out) reports the layout's
// max_range_m, hit_static = -1 and hit_moving = -1. Points are in the car frame (x forward,
// y left, z up from the ground), the hit point or, without a hit, the ray's
// end point.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace parkrl {

struct Scan {
  std::vector<double> range_m;
  std::vector<int> hit_static;              // index into Scenario::statics, -1: nothing, kMapLine: drawn
  std::vector<int> hit_moving;              // index into Scenario::traffic's vehicles, -1: not one
  // The hit moving vehicle's ground velocity along the ray (m/s, positive
  // away from the car): what a Doppler lidar or radar measures, less the
  // car's own motion. 0 for a static, or no hit.
  std::vector<double> radial_velocity_m_s;
  std::vector<Eigen::Vector3d> point_car_m; // see above
  double max_range_m = 0.0;

  // hit_static of a ray that met a line drawn from the map (env/map_slot_edge.h), not a static.
  static constexpr int kMapLine = -2;
  // Ray i met something, static, moving or drawn.
  bool hit(size_t i) const {
    return hit_static[i] >= 0 || hit_static[i] == kMapLine || (i < hit_moving.size() && hit_moving[i] >= 0);
  }
  int hit_count() const;
  double min_range_m() const;  // max_range_m for an empty scan
};

}  // namespace parkrl
