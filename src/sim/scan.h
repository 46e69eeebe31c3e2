// Scan: one sweep of the range sensor. Ranges are measured from each ray's
// origin; a ray that hits nothing (or drops out) reports the layout's
// max_range_m and hit_static = -1. Points are in the car frame (x forward,
// y left, z up from the ground), the hit point or, without a hit, the ray's
// end point.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace parkrl {

struct Scan {
  std::vector<double> range_m;
  std::vector<int> hit_static;              // index into Scenario::statics, -1: nothing
  std::vector<Eigen::Vector3d> point_car_m; // see above
  double max_range_m = 0.0;

  int hit_count() const;
  double min_range_m() const;  // max_range_m for an empty scan
};

}  // namespace parkrl
