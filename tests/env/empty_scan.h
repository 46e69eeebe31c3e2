// A scan in which no ray met anything, for tests that draw map lines into one.
#pragma once

#include "scenario/ray_layout.h"
#include "sim/scan.h"

namespace parkrl::test {

inline Scan empty_scan(const RayLayout& layout) {
  Scan s;
  s.max_range_m = layout.max_range_m;
  for (size_t i = 0; i < layout.rays.size(); ++i) {
    s.range_m.push_back(layout.max_range_m);
    s.hit_static.push_back(-1);
    s.hit_moving.push_back(-1);
    s.radial_velocity_m_s.push_back(0.0);
    s.point_car_m.emplace_back(0.0, 0.0, layout.mount_height_m);
  }
  return s;
}

}  // namespace parkrl::test
