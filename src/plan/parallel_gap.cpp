#include "plan/parallel_gap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkrl {

double parallel_gap_m(const Scenario& sc) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!is_parallel_slot(sc.target)) return kInf;
  const OrientedBox& slot = sc.target.box;
  const Vec2 along = heading_dir(slot.heading_rad);
  const Vec2 across(-along.y(), along.x());
  const double half_width_m = 0.5 * slot.width_m;
  double ahead_m = kInf, behind_m = kInf;
  for (const StaticBox& s : sc.statics) {
    double lo = kInf, hi = -kInf, side_lo = kInf, side_hi = -kInf;
    for (const Vec2& corner : s.box.corners()) {
      const Vec2 d = corner - slot.centre_m;
      lo = std::min(lo, d.dot(along));
      hi = std::max(hi, d.dot(along));
      side_lo = std::min(side_lo, d.dot(across));
      side_hi = std::max(side_hi, d.dot(across));
    }
    if (side_hi <= -half_width_m || side_lo >= half_width_m) continue;  // beside the row
    if (lo > 0.0) ahead_m = std::min(ahead_m, lo);
    if (hi < 0.0) behind_m = std::min(behind_m, -hi);
  }
  return ahead_m + behind_m;
}

}  // namespace parkrl
