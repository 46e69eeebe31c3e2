// RayLayout: where the range sensor's rays start and point, in the car frame
// (x forward, y left, origin at the body centre on the ground). Plain data;
// presets in scenario/vehicle_presets.h, YAML in scenario/vehicle_yaml.h.
#pragma once

#include <string>
#include <vector>

namespace parkrl {

struct RaySpec {
  double x_m = 0.0;  // origin in the car frame
  double y_m = 0.0;
  double angle_rad = 0.0;  // direction, counter-clockwise from the car's +x
  bool operator==(const RaySpec&) const = default;
};

struct RayLayout {
  std::string name = "rarlap";
  std::vector<RaySpec> rays;
  double max_range_m = 8.0;  // a ray that hits nothing reports this range
  double mount_height_m = 0.5;
  double noise_std_m = 0.0;  // Gaussian range noise (seeded per scanner)
  double dropout = 0.0;      // probability that a ray reports max range
  bool operator==(const RayLayout&) const = default;
};

}  // namespace parkrl
