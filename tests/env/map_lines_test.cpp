// Lines from the map drawn into a scan: a segment shortens the rays that
// meet it before their own hit, the lot's bounds are four of them seen at
// every mount height, and the env with the bounds drawn keeps a masked car
// inside a lot that has no wall at its bounds.
#include "env/map_lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "env/parking_env.h"
#include "empty_scan.h"
#include "scenario/vehicle_presets.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

using test::empty_scan;

TEST(MapLines, ALineShortensOnlyTheRaysThatMeetItFirst) {
  RayLayout layout;
  layout.max_range_m = 10.0;
  layout.mount_height_m = 0.5;
  layout.rays = {{0.0, 0.0, 0.0}, {0.0, 0.0, kPi}, {1.0, 0.5, kPi / 2}};
  const Pose2 car{2.0, 1.0, 0.0};
  Scan scan = empty_scan(layout);
  scan.range_m[1] = 0.5;  // a parked car nearer than the line behind
  scan.hit_static[1] = 4;
  draw_map_line({5.0, -3.0}, {5.0, 3.0}, car, layout, &scan);   // 3 m ahead
  draw_map_line({-1.0, -3.0}, {-1.0, 3.0}, car, layout, &scan);  // 3 m behind
  EXPECT_NEAR(scan.range_m[0], 3.0, 1e-9);
  EXPECT_EQ(scan.hit_static[0], Scan::kMapLine);
  EXPECT_NEAR(scan.point_car_m[0].x(), 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(scan.range_m[1], 0.5) << "the nearer hit stays";
  EXPECT_EQ(scan.hit_static[1], 4);
  EXPECT_DOUBLE_EQ(scan.range_m[2], 10.0) << "parallel to both lines";
  EXPECT_FALSE(scan.hit(2));
}

TEST(MapLines, TheBoundsAreSeenOnEverySideAtAnyHeight) {
  RayLayout high = ring_layout("ring", 4, 20.0, 1.5);  // rays at 0, 90, 180, 270 degrees
  const Bounds2 bounds{{0.0, 0.0}, {20.0, 10.0}};
  const OrientedBox slot{{6.0, 1.5}, 0.0, 2.5, 2.0};  // 0.5 m in from the bottom side, 3.75 m from the left
  const double all = std::numeric_limits<double>::infinity();
  const Pose2 car{4.0, 3.0, kPi / 2};  // facing +y
  Scan scan = empty_scan(high);
  draw_lot_bounds(bounds, slot, all, car, high, &scan);
  // Car frame: ahead is +y (7 m), left is -x (4 m), behind -y (3 m), right +x (16 m).
  EXPECT_NEAR(scan.range_m[0], 7.0, 1e-9);
  EXPECT_NEAR(scan.range_m[1], 4.0, 1e-9);
  EXPECT_NEAR(scan.range_m[2], 3.0, 1e-9);
  EXPECT_NEAR(scan.range_m[3], 16.0, 1e-9);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(scan.hit_static[i], Scan::kMapLine) << "ray " << i;

  Scan none = empty_scan(high);
  draw_lot_bounds(Bounds2::empty(), slot, all, car, high, &none);
  EXPECT_DOUBLE_EQ(none.range_m[0], 20.0) << "no bounds, nothing drawn";
}

TEST(MapLines, OnlyTheSidesNearTheSlotWhenAskedTo) {
  RayLayout high = ring_layout("ring", 4, 20.0, 1.5);
  const Bounds2 bounds{{0.0, 0.0}, {20.0, 10.0}};
  const OrientedBox slot{{6.0, 1.5}, 0.0, 2.5, 2.0};  // sides at x 4.75-7.25, y 0.5-2.5
  const Pose2 car{4.0, 3.0, kPi / 2};
  Scan near = empty_scan(high);
  draw_lot_bounds(bounds, slot, 1.0, car, high, &near);
  EXPECT_NEAR(near.range_m[2], 3.0, 1e-9) << "the bottom side, 0.5 m from the slot";
  EXPECT_FALSE(near.hit(0)) << "the top side, 7.5 m from it";
  EXPECT_FALSE(near.hit(1)) << "the left side, 4.75 m from it";
  EXPECT_FALSE(near.hit(3));
  Scan wider = empty_scan(high);
  draw_lot_bounds(bounds, slot, 5.0, car, high, &wider);
  EXPECT_NEAR(wider.range_m[1], 4.0, 1e-9) << "the left side within 5 m";
  EXPECT_FALSE(wider.hit(0));
}

// Bays without their walls: the lot's bounds stand where the walls were,
// with nothing there for the rays. Driven straight ahead with the mask, the
// car leaves the lot unless the bounds are drawn.
TEST(MapLines, TheDrawnBoundsKeepAMaskedCarInAnOpenLot) {
  ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/bay.yaml"));
  spec.lot.walls = false;
  const auto sampler = std::make_shared<GeneratorSampler>(std::make_shared<const ScenarioGenerator>(spec));
  const float straight[2] = {0.0f, 1.0f};
  int left_the_lot[2] = {0, 0};
  for (const bool drawn : {false, true}) {
    EnvConfig cfg;
    cfg.max_steps = 300;
    cfg.sensor = "lidar120";
    cfg.action_mask.enabled = true;
    cfg.map_lot_bounds = drawn;
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      ParkingEnv env(cfg, sampler, seed);
      std::vector<float> obs(env.spec().observation_size);
      env.reset(obs.data());
      StepResult r;
      for (int i = 0; i < cfg.max_steps && !r.terminated && !r.truncated; ++i) r = env.step(straight, obs.data());
      EXPECT_FALSE(r.info.collision) << "seed " << seed << (drawn ? ", drawn" : "");
      left_the_lot[drawn] += r.info.out_of_bounds ? 1 : 0;
    }
  }
  EXPECT_GT(left_the_lot[false], 0) << "without the line some car drives out of the lot";
  EXPECT_EQ(left_the_lot[true], 0);
}

// The same lot with the bounds given to the mask alone
// (action_mask.lot_bounds): the car stays in, and the rays that the policy
// observes never see a drawn line.
TEST(MapLines, TheMaskAloneKeepsTheCarInAndTheRaysSeeNoLine) {
  ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/bay.yaml"));
  spec.lot.walls = false;
  const auto sampler = std::make_shared<GeneratorSampler>(std::make_shared<const ScenarioGenerator>(spec));
  const float straight[2] = {0.0f, 1.0f};
  EnvConfig cfg;
  cfg.max_steps = 300;
  cfg.sensor = "lidar120";
  cfg.action_mask.enabled = true;
  cfg.action_mask.lot_bounds = true;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    ParkingEnv env(cfg, sampler, seed);
    std::vector<float> obs(env.spec().observation_size);
    env.reset(obs.data());
    StepResult r;
    int drawn_hits = 0;
    for (int i = 0; i < cfg.max_steps && !r.terminated && !r.truncated; ++i) {
      r = env.step(straight, obs.data());
      for (const int hit : std::as_const(env).scan().hit_static) drawn_hits += hit == Scan::kMapLine ? 1 : 0;
    }
    EXPECT_FALSE(r.info.collision) << "seed " << seed;
    EXPECT_FALSE(r.info.out_of_bounds) << "seed " << seed;
    EXPECT_EQ(drawn_hits, 0) << "seed " << seed;
  }
}

// At a parallel slot the key map_lot_bounds_at_parallel leaves the bounds
// out: the scan is the one without the key.
TEST(MapLines, TheBoundsCanBeLeftOutAtParallelSlots) {
  ScenarioSpec spec = load_scenario_spec(test::source_path("scenarios/parallel_normal.yaml"));
  spec.lot.walls = false;
  spec.lot.curbs = false;
  const auto sampler = std::make_shared<GeneratorSampler>(std::make_shared<const ScenarioGenerator>(spec));
  int drawn_hits[2] = {0, 0};
  for (const bool at_parallel : {false, true}) {
    EnvConfig cfg;
    cfg.sensor = "lidar120";
    cfg.map_lot_bounds = true;
    cfg.map_lot_bounds_at_parallel = at_parallel;
    ParkingEnv env(cfg, sampler, 5);
    std::vector<float> obs(env.spec().observation_size);
    env.reset(obs.data());
    const Scan& scan = std::as_const(env).scan();
    for (const int hit : scan.hit_static) drawn_hits[at_parallel] += hit == Scan::kMapLine ? 1 : 0;
  }
  EXPECT_EQ(drawn_hits[false], 0);
  EXPECT_GT(drawn_hits[true], 0);
}

}  // namespace
}  // namespace parkrl
