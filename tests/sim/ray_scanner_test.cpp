// Ray scans against boxes at analytic distances (tolerance 1e-9 m, docs/architecture.md).
#include "sim/ray_scanner.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <filesystem>

#include "scenario/vehicle_presets.h"
#include "sim/point_cloud.h"
#include "sim/sim_scenes.h"
#include "test_paths.h"

namespace parkrl {
namespace {

const Pose2 kCarPose{2.0, -1.0, 0.3};

// A 0.5 m deep, 3 m wide box whose near face is square to ray `ray` at
// `distance_m` from the ray's origin, for a car at kCarPose.
StaticBox box_on_ray(const RaySpec& ray, double distance_m) {
  const Vec2 fwd = heading_dir(kCarPose.heading_rad);
  const Vec2 left(-fwd.y(), fwd.x());
  const Vec2 origin = Vec2(kCarPose.x_m, kCarPose.y_m) + ray.x_m * fwd + ray.y_m * left;
  const double heading = kCarPose.heading_rad + ray.angle_rad;
  return test::wall_box("box", origin + (distance_m + 0.25) * heading_dir(heading), heading, 0.5, 3.0);
}

TEST(RayScannerTest, EveryPresetRayHitsABoxAtItsDistance) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  for (const std::string& preset : sensor_preset_names()) {
    RayLayout layout = ray_layout_preset(preset, "test");
    RayScanner scanner(layout);
    Scan scan;
    for (size_t i = 0; i < layout.rays.size(); ++i) {
      const double distance_m = 3.0 + 0.37 * static_cast<double>(i % 7);
      Scenario sc = test::empty_scene();
      sc.statics.push_back(box_on_ray(layout.rays[i], distance_m));
      World world(sc, car);
      world.reset(kCarPose);
      scanner.scan(world, &scan);
      ASSERT_EQ(scan.range_m.size(), layout.rays.size());
      EXPECT_NEAR(scan.range_m[i], distance_m, 1e-9) << preset << " ray " << i;
      EXPECT_EQ(scan.hit_static[i], 0) << preset << " ray " << i;
      const Eigen::Vector3d& p = scan.point_car_m[i];
      EXPECT_NEAR(p.head<2>().norm(), distance_m, 1e-9);  // rays start at the body centre
      EXPECT_NEAR(p.z(), layout.mount_height_m, 1e-12);
    }
  }
}

TEST(RayScannerTest, ARayThatHitsNothingReportsMaxRange) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  Scenario sc = test::empty_scene();
  sc.statics.push_back(test::wall_box("far", {30.0, 0.0}, 0.0, 1.0, 1.0));  // beyond 10 m
  World world(sc, car);
  world.reset(kCarPose);
  for (const std::string& preset : sensor_preset_names()) {
    RayScanner scanner(ray_layout_preset(preset, "test"));
    Scan scan;
    scanner.scan(world, &scan);
    EXPECT_EQ(scan.hit_count(), 0) << preset;
    for (double r : scan.range_m) EXPECT_EQ(r, scan.max_range_m);
    EXPECT_EQ(scan.min_range_m(), scan.max_range_m);
  }
}

TEST(RayScannerTest, TheNearestOfTwoBoxesWinsAndCurbsPassBelowTheRays) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  RayLayout layout = ray_layout_preset("rarlap", "test");
  Scenario sc = test::empty_scene();
  sc.statics.push_back(box_on_ray(layout.rays[1], 6.0));
  sc.statics.push_back(box_on_ray(layout.rays[1], 4.0));
  StaticBox curb = box_on_ray(layout.rays[2], 2.0);
  curb.kind = StaticKind::kCurb;  // 0.15 m high, below the 0.5 m mount
  sc.statics.push_back(curb);
  World world(sc, car);
  world.reset(kCarPose);
  RayScanner scanner(layout);
  Scan scan;
  scanner.scan(world, &scan);
  EXPECT_NEAR(scan.range_m[1], 4.0, 1e-9);
  EXPECT_EQ(scan.hit_static[1], 1);
  EXPECT_EQ(scan.hit_static[2], -1);
}

// lidar120_low is lidar120 below the curbs: a curb on a ray is a hit for
// it only, a parked car the same hit for both.
TEST(RayScannerTest, TheLowRingSeesCurbsAndWhatTheHighRingSees) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  const RayLayout high = ray_layout_preset("lidar120", "test");
  const RayLayout low = ray_layout_preset("lidar120_low", "test");
  ASSERT_EQ(high.rays, low.rays);
  Scenario sc = test::empty_scene();
  StaticBox curb = box_on_ray(high.rays[0], 2.0);
  curb.kind = StaticKind::kCurb;
  sc.statics.push_back(curb);
  StaticBox parked = box_on_ray(high.rays[30], 3.0);
  parked.kind = StaticKind::kParkedCar;
  sc.statics.push_back(parked);
  World world(sc, car);
  world.reset(kCarPose);
  RayScanner high_scanner(high), low_scanner(low);
  Scan h, l;
  high_scanner.scan(world, &h);
  low_scanner.scan(world, &l);
  EXPECT_EQ(h.hit_static[0], -1);
  EXPECT_EQ(h.range_m[0], h.max_range_m);
  EXPECT_EQ(l.hit_static[0], 0);
  EXPECT_NEAR(l.range_m[0], 2.0, 1e-9);
  EXPECT_NEAR(h.range_m[30], 3.0, 1e-9);
  EXPECT_NEAR(l.range_m[30], 3.0, 1e-9);
  int curb_rays = 0;
  for (size_t i = 0; i < low.rays.size(); ++i) {
    if (h.hit_static[i] == 1) {  // the parked car: the same hit for both
      EXPECT_EQ(l.hit_static[i], 1) << "ray " << i;
      EXPECT_NEAR(l.range_m[i], h.range_m[i], 1e-9) << "ray " << i;
    }
    EXPECT_NE(h.hit_static[i], 0) << "ray " << i << ": the high ring saw the curb";
    if (l.hit_static[i] == 0) ++curb_rays;
  }
  EXPECT_GT(curb_rays, 1);  // the curb spans several rays of the low ring
}

TEST(RayScannerTest, NoiseAndDropoutAreSeeded) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  RayLayout layout = ray_layout_preset("lidar64", "test");
  layout.noise_std_m = 0.05;
  layout.dropout = 0.2;
  Scenario sc = test::empty_scene();
  sc.statics.push_back(test::wall_box("ring", {2.0, -1.0}, 0.0, 8.0, 8.0));  // the car inside: every ray hits
  World world(sc, car);
  world.reset(kCarPose);
  RayScanner a(layout, 7), b(layout, 7), c(layout, 8);
  Scan sa, sb, sc_scan;
  a.scan(world, &sa);
  b.scan(world, &sb);
  c.scan(world, &sc_scan);
  EXPECT_EQ(sa.range_m, sb.range_m);
  EXPECT_NE(sa.range_m, sc_scan.range_m);
  const int dropped = 64 - sa.hit_count();
  EXPECT_GT(dropped, 2);  // 20 % of 64 = 12.8 expected
  EXPECT_LT(dropped, 30);
}

TEST(PointCloudTest, APcdFileReadsBackWithTheHitPoints) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  RayLayout layout = ray_layout_preset("rarlap", "test");
  Scenario sc = test::empty_scene();
  sc.statics.push_back(box_on_ray(layout.rays[0], 3.0));
  sc.statics.push_back(box_on_ray(layout.rays[5], 5.5));
  World world(sc, car);
  world.reset(kCarPose);
  RayScanner scanner(layout);
  Scan scan;
  scanner.scan(world, &scan);
  const pcl::PointCloud<pcl::PointXYZ> cloud = scan_to_cloud(scan);
  ASSERT_EQ(static_cast<int>(cloud.size()), scan.hit_count());
  const std::string path = (test::temp_dir("scan_pcd") / "scan.pcd").string();
  write_scan_pcd(scan, path);
  pcl::PointCloud<pcl::PointXYZ> back;
  ASSERT_EQ(pcl::io::loadPCDFile(path, back), 0);
  ASSERT_EQ(back.size(), cloud.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].x, cloud[i].x);  // binary PCD keeps the floats exactly
    EXPECT_EQ(back[i].y, cloud[i].y);
    EXPECT_EQ(back[i].z, cloud[i].z);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace parkrl
