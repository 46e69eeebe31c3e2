// Moving traffic in the World: kinematic boxes at their recorded poses that
// the car's body meets (a collision told apart from static ones) and the
// rays see, present only while their track lasts.
#include <gtest/gtest.h>

#include "scenario/ray_layout.h"
#include "scenario/vehicle_presets.h"
#include "sim/ray_scanner.h"
#include "sim/sim_scenes.h"
#include "sim/world.h"

namespace parkrl {
namespace {

VehicleControl stand() {
  VehicleControl u;
  u.speed_m_s = 0.0;
  return u;
}

// A vehicle driving +x along y = 0 at `speed` from x0, from start_s for `seconds`.
TrafficVehicle driving(double x0_m, double speed_m_s, double start_s, double seconds, double period_s = 0.1) {
  TrafficVehicle v;
  v.id = "car_a";
  v.length_m = 4.5;
  v.width_m = 1.8;
  v.start_s = start_s;
  for (int k = 0; k * period_s <= seconds + 1e-9; ++k) v.poses.push_back({x0_m + speed_m_s * k * period_s, 0.0, 0.0});
  return v;
}

Scenario scene_with(std::vector<TrafficVehicle> vehicles) {
  Scenario sc = test::empty_scene();
  sc.statics.push_back(test::wall_box("far_wall", {0.0, 100.0}, 0.0, 10.0, 0.3));
  sc.traffic.period_s = 0.1;
  sc.traffic.vehicles = std::move(vehicles);
  return sc;
}

TEST(WorldTraffic, AVehicleThatDrivesIntoTheStandingCarIsAMovingCollision) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  // From 20 m behind at 5 m/s: it reaches the car's rear after ~3.2 s.
  World world(scene_with({driving(-20.0, 5.0, 0.0, 8.0)}), car);
  world.reset({0.0, 0.0, 0.0});
  double hit_s = -1.0;
  for (int i = 0; i < 400 && hit_s < 0.0; ++i) {
    world.step(stand());
    if (world.events().collision) hit_s = world.time_s();
  }
  ASSERT_GT(hit_s, 0.0) << "no collision";
  // Bumper to bumper: 20 - 4.5/2 - 4.6/2 = 15.45 m at 5 m/s = 3.09 s (one step of slack).
  EXPECT_NEAR(hit_s, 3.09, 0.03);
  EXPECT_TRUE(world.events().collision_moving);
  EXPECT_EQ(world.events().collision_vehicle, 0);
  EXPECT_EQ(world.events().collision_static, -1);
}

TEST(WorldTraffic, AReactiveVehicleHoldsBehindTheStandingCarAndItsFollowerBehindIt) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  // Two vehicles from behind at 5 m/s, 8 m apart: the first holds 1 m short
  // of the car, the second 1 m short of the first.
  TrafficVehicle first = driving(-20.0, 5.0, 0.0, 8.0);
  TrafficVehicle second = driving(-28.0, 5.0, 0.0, 8.0);
  second.id = "car_b";
  Scenario sc = scene_with({first, second});
  sc.traffic.holds_for_car = true;
  World world(sc, car);
  world.reset({0.0, 0.0, 0.0});
  for (int i = 0; i < 300; ++i) {
    world.step(stand());
    ASSERT_FALSE(world.events().collision) << "at " << world.time_s() << " s";
  }
  const std::vector<TrafficNow>& now = world.traffic();
  ASSERT_EQ(now.size(), 2u);
  ASSERT_TRUE(now[0].present);
  // Its front (centre + 2.25 m) within a step's travel (0.1 m) of 1 m behind the car's rear (-2.3 m).
  EXPECT_NEAR(now[0].box.centre_m.x() + 2.25, -2.3 - 1.0, 0.11);
  EXPECT_EQ(now[0].velocity_m_s, Vec2::Zero());
  EXPECT_LT(now[0].track_time_s, world.time_s() - 2.0);  // it has held for over 2 s
  EXPECT_NEAR(now[1].box.centre_m.x() + 2.25, now[0].box.centre_m.x() - 2.25 - 1.0, 0.11);
}

TEST(WorldTraffic, AReactiveVehicleThatReversesHoldsForTheCarBehindIt) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  // Heading +x but backing towards the car at 1 m/s, as a car pulls out of
  // a space backwards: its rear (centre - 2.25 m) stops 1 m short of the
  // car's front (2.3 m).
  TrafficVehicle reversing = driving(12.0, -1.0, 0.0, 10.0);
  Scenario sc = scene_with({reversing});
  sc.traffic.holds_for_car = true;
  World world(sc, car);
  world.reset({0.0, 0.0, 0.0});
  for (int i = 0; i < 500; ++i) {
    world.step(stand());
    ASSERT_FALSE(world.events().collision) << "at " << world.time_s() << " s";
  }
  const TrafficNow& now = world.traffic()[0];
  ASSERT_TRUE(now.present);
  EXPECT_NEAR(now.box.centre_m.x() - 2.25, 2.3 + 1.0, 0.03);
  EXPECT_EQ(now.velocity_m_s, Vec2::Zero());
}

TEST(WorldTraffic, AVehicleIsNotThereBeforeItsStartOrAfterItsTrack) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  // Standing where it overlaps the car's front by 0.55 m, but only from 1 s to 1.5 s.
  TrafficVehicle through = driving(4.0, 0.0, 1.0, 0.5);
  World world(scene_with({through}), car);
  world.reset({0.0, 0.0, 0.0});
  EXPECT_FALSE(world.events().collision);
  while (world.time_s() < 0.98) {
    world.step(stand());
    ASSERT_FALSE(world.events().collision) << "at " << world.time_s() << " s";
  }
  bool met = false;
  while (world.time_s() < 1.4) {
    world.step(stand());
    met = met || world.events().collision_moving;
  }
  EXPECT_TRUE(met);
  // The same scene set again (set_scenario reuses the geoms) after the track: nothing.
  world.set_scenario(scene_with({driving(4.0, 0.0, 0.0, 0.2)}));
  world.reset({0.0, 0.0, 0.0});
  for (int i = 0; i < 20; ++i) world.step(stand());
  EXPECT_FALSE(world.events().collision);
}

TEST(WorldTraffic, TheRaysSeeAMovingVehicleWhereItIsNow) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  // A vehicle ahead of the car, moving away at 2 m/s from 10 m (centre).
  World world(scene_with({driving(10.0, 2.0, 0.0, 5.0)}), car);
  world.reset({0.0, 0.0, 0.0});
  RayLayout layout = ray_layout_preset("lidar120", "test");
  RayScanner scanner(layout);
  Scan scan;
  scanner.scan(world, &scan);
  auto forward_ray = [&] {
    size_t best = 0;
    for (size_t i = 0; i < layout.rays.size(); ++i) {
      if (std::abs(layout.rays[i].angle_rad) < std::abs(layout.rays[best].angle_rad)) best = i;
    }
    return best;
  };
  const size_t f = forward_ray();
  ASSERT_EQ(scan.hit_moving[f], 0);
  EXPECT_EQ(scan.hit_static[f], -1);
  EXPECT_TRUE(scan.hit(f));
  const double at_0 = scan.range_m[f];
  // The vehicle's rear at 10 - 2.25 = 7.75 m, seen from the ray's origin.
  EXPECT_NEAR(at_0 + layout.rays[f].x_m, 7.75, 0.01);
  for (int i = 0; i < 50; ++i) world.step(stand());  // 1 s: 2 m further
  scanner.scan(world, &scan);
  EXPECT_NEAR(scan.range_m[f] - at_0, 2.0, 0.01);
  // Moving away at 2 m/s along the ray; the far wall's rays read 0.
  EXPECT_NEAR(scan.radial_velocity_m_s[f], 2.0, 1e-9);
  for (size_t i = 0; i < scan.range_m.size(); ++i) {
    if (scan.hit_moving[i] < 0) {
      EXPECT_EQ(scan.radial_velocity_m_s[i], 0.0) << "ray " << i;
    }
  }
  EXPECT_GE(scan.hit_count(), 1);
}

}  // namespace
}  // namespace parkrl
