#include "env/map_slot_edge.h"

#include <cmath>
#include <limits>

#include "env/map_lines.h"

namespace parkrl {

std::array<Vec2, 2> slot_back_edge(const ScenarioTarget& target, double extend_m) {
  const std::array<Vec2, 4> c = target.box.corners();
  // The side whose middle lies furthest in, from the aisle end through the centre.
  const Vec2 in = target.box.centre_m - target.aisle_end_m;
  int far = 0;
  double far_m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const double d = (0.5 * (c[i] + c[(i + 1) % 4]) - target.aisle_end_m).dot(in);
    if (d > far_m) far_m = d, far = i;
  }
  const Vec2 a = c[far], b = c[(far + 1) % 4];
  const Vec2 along = (b - a).normalized();
  return {a - extend_m * along, b + extend_m * along};
}

bool draws_map_slot_edge(const EnvConfig& config, const ScenarioTarget& target) {
  return config.map_slot_edge && is_parallel_slot(target);
}

StaticBox map_slot_edge_curb(const ScenarioTarget& target) {
  constexpr double kDepth_m = 0.3;
  const std::array<Vec2, 2> e = slot_back_edge(target, kMapSlotEdgeExtend_m);
  const Vec2 middle = 0.5 * (e[0] + e[1]);
  const Vec2 out = (middle - target.box.centre_m).normalized();
  const Vec2 along = e[1] - e[0];
  return {"map_slot_edge", StaticKind::kCurb,
          {middle + 0.5 * kDepth_m * out, std::atan2(along.y(), along.x()), along.norm(), kDepth_m}};
}

void draw_slot_back_edge(const ScenarioTarget& target, const Pose2& body, const RayLayout& layout,
                         double curb_height_m, Scan* scan) {
  if (layout.mount_height_m > curb_height_m) return;
  const std::array<Vec2, 2> edge = slot_back_edge(target, kMapSlotEdgeExtend_m);
  draw_map_line(edge[0], edge[1], body, layout, scan);
}

}  // namespace parkrl
