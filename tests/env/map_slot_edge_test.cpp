// The target slot's back edge from the map, drawn into a scan as a curb:
// which side is the back, which rays it shortens and to what range, and
// that a layout mounted above curb height does not see it.
#include "env/map_slot_edge.h"

#include <gtest/gtest.h>

#include <cmath>

#include "empty_scan.h"
#include "scenario/vehicle_presets.h"

namespace parkrl {
namespace {

// A parallel slot 6 x 2.2 m centred at (10, 4.6), along x, entered from y = 3.5.
ScenarioTarget parallel_slot() {
  ScenarioTarget t;
  t.box = {{10.0, 4.6}, 0.0, 6.0, 2.2};
  t.aisle_end_m = {10.0, 3.5};
  return t;
}

using test::empty_scan;

TEST(MapSlotEdge, TheBackEdgeIsTheSideAwayFromTheAisle) {
  const std::array<Vec2, 2> e = slot_back_edge(parallel_slot(), 1.0);
  EXPECT_NEAR(e[0].y(), 5.7, 1e-9);
  EXPECT_NEAR(e[1].y(), 5.7, 1e-9);
  EXPECT_NEAR(std::abs(e[1].x() - e[0].x()), 8.0, 1e-9) << "6 m and 1 m at either end";
}

TEST(MapSlotEdge, ShortensTheLowRaysThatMeetIt) {
  // One ray from the body centre to the left (+y), one to the right, one along +x.
  RayLayout low;
  low.max_range_m = 10.0;
  low.mount_height_m = 0.1;
  low.rays = {{0.0, 0.0, kPi / 2}, {0.0, 0.0, -kPi / 2}, {0.0, 0.0, 0.0}};
  const Pose2 car{10.0, 2.0, 0.0};  // 3.7 m below the edge, facing +x
  Scan scan = empty_scan(low);
  draw_slot_back_edge(parallel_slot(), car, low, 0.15, &scan);
  EXPECT_NEAR(scan.range_m[0], 3.7, 1e-9);
  EXPECT_EQ(scan.hit_static[0], Scan::kMapLine);
  EXPECT_TRUE(scan.hit(0));
  EXPECT_NEAR(scan.point_car_m[0].y(), 3.7, 1e-9);
  EXPECT_DOUBLE_EQ(scan.range_m[1], 10.0) << "away from the edge";
  EXPECT_FALSE(scan.hit(1));
  EXPECT_DOUBLE_EQ(scan.range_m[2], 10.0) << "along it";

  // A real hit nearer than the edge stays.
  Scan nearer = empty_scan(low);
  nearer.range_m[0] = 2.0;
  nearer.hit_static[0] = 3;
  draw_slot_back_edge(parallel_slot(), car, low, 0.15, &nearer);
  EXPECT_DOUBLE_EQ(nearer.range_m[0], 2.0);
  EXPECT_EQ(nearer.hit_static[0], 3);

  // Mounted above the curbs, the rays see no curb and no edge.
  RayLayout high = low;
  high.mount_height_m = 0.5;
  Scan above = empty_scan(high);
  draw_slot_back_edge(parallel_slot(), car, high, 0.15, &above);
  EXPECT_DOUBLE_EQ(above.range_m[0], 10.0);
}

// On a heading: the car turned by 90 degrees sees the edge ahead.
TEST(MapSlotEdge, WorksInTheCarFrame) {
  RayLayout low = ring_layout("ring", 4, 10.0, 0.1);  // rays at 0, 90, 180, 270 degrees
  const Pose2 car{9.0, 3.0, kPi / 2};
  Scan scan = empty_scan(low);
  draw_slot_back_edge(parallel_slot(), car, low, 0.15, &scan);
  int shortened = 0;
  for (size_t i = 0; i < low.rays.size(); ++i) {
    if (!scan.hit(i)) continue;
    ++shortened;
    EXPECT_NEAR(scan.range_m[i], 2.7, 0.05) << "ray " << i;
  }
  EXPECT_EQ(shortened, 1);
}

}  // namespace
}  // namespace parkrl
