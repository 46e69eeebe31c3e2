// World physics against analytic answers; each check states its tolerance.
#include "sim/world.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include <Eigen/QR>
#include <ode/ode.h>

#include <cmath>
#include <thread>

#include "scenario/vehicle_presets.h"
#include "sim/ackermann.h"
#include "sim/ode_runtime.h"
#include "sim/sim_scenes.h"

namespace parkrl {
namespace {

VehicleControl speed(double speed_m_s, double steer_rad = 0.0) {
  VehicleControl u;
  u.speed_m_s = speed_m_s;
  u.steer_rad = steer_rad;
  return u;
}

Vec2 rear_axle_m(const VehicleState& s, const VehicleParams& v) {
  return Vec2(s.pose.x_m, s.pose.y_m) - 0.5 * v.wheelbase_m * heading_dir(s.pose.heading_rad);
}

TEST(WorldTest, RestsOnItsWheelsAtTheStartPose) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  World world(test::empty_scene(), car);
  world.reset({3.0, 4.0, 0.5});
  for (int i = 0; i < 100; ++i) world.step(speed(0.0));
  const VehicleState& s = world.state();
  // Tolerance: 1 mm of creep and 1e-4 rad of yaw over 2 s at rest.
  EXPECT_NEAR(s.pose.x_m, 3.0, 1e-3);
  EXPECT_NEAR(s.pose.y_m, 4.0, 1e-3);
  EXPECT_NEAR(s.pose.heading_rad, 0.5, 1e-4);
  for (bool c : s.wheel_contact) EXPECT_TRUE(c);
  EXPECT_FALSE(world.events().collision);
}

TEST(WorldTest, DrivesStraightWithinOneCentimetreOver50Metres) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  World world(test::empty_scene(), car);
  world.reset({0.0, 0.0, 0.0});
  int steps = 0;
  double max_lateral_m = 0.0;
  while (world.state().pose.x_m < 50.0 && steps < 5000) {
    world.step(speed(3.0));
    max_lateral_m = std::max(max_lateral_m, std::abs(world.state().pose.y_m));
    ++steps;
  }
  ASSERT_GE(world.state().pose.x_m, 50.0) << "the car did not cover 50 m";
  EXPECT_LT(max_lateral_m, 0.01);
  EXPECT_NEAR(world.state().speed_m_s, 3.0, 0.05);  // the speed controller holds 3 m/s within 5 cm/s
  EXPECT_EQ(world.state().gear, Gear::kForward);
}

TEST(WorldTest, ANonFiniteControlIsRefusedAndTheWorldDrivesOn) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  World world(test::empty_scene(), car);
  world.reset({0.0, 0.0, 0.0});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(world.step(speed(nan)), std::invalid_argument);
  VehicleControl steer = speed(1.0);
  steer.steer_rad = std::numeric_limits<double>::infinity();
  EXPECT_THROW(world.step(steer), std::invalid_argument);
  for (int i = 0; i < 50; ++i) world.step(speed(2.0));  // refused before ODE saw it: the state is intact
  EXPECT_GT(world.state().pose.x_m, 0.5);
  EXPECT_TRUE(std::isfinite(world.state().pose.y_m));
}

TEST(WorldTest, ReversesWhenTheSpeedIsNegative) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  World world(test::empty_scene(), car);
  world.reset({0.0, 0.0, 0.0});
  for (int i = 0; i < 200; ++i) world.step(speed(-1.5));
  EXPECT_LT(world.state().pose.x_m, -4.0);
  EXPECT_NEAR(world.state().speed_m_s, -1.5, 0.05);
  EXPECT_EQ(world.state().gear, Gear::kReverse);
}

// Kasa's least-squares circle fit; returns the radius.
double fit_circle_radius_m(const std::vector<Vec2>& pts) {
  Eigen::MatrixXd a(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    a(i, 0) = pts[i].x();
    a(i, 1) = pts[i].y();
    a(i, 2) = 1.0;
    b(i) = pts[i].squaredNorm();
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  const Vec2 centre(c(0) / 2, c(1) / 2);
  return std::sqrt(c(2) + centre.squaredNorm());
}

TEST(WorldTest, LowSpeedTurningRadiusFollowsTheAckermannGeometry) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  for (double steer : {0.15, 0.3, 0.45, 0.6}) {
    World world(test::empty_scene(), car);
    world.reset({0.0, 0.0, 0.0});
    for (int i = 0; i < 150; ++i) world.step(speed(1.0, steer));  // settle: steering in place, speed reached
    std::vector<Vec2> rear;
    double turned_rad = 0.0;
    while (turned_rad < 2.0 * kPi) {
      world.step(speed(1.0, steer));
      turned_rad += world.state().yaw_rate_rad_s * world.config().step_s;
      rear.push_back(rear_axle_m(world.state(), car));
      ASSERT_LT(rear.size(), 20000u);
    }
    const double expected_m = rear_axle_turn_radius_m(steer, car.wheelbase_m);
    // Tolerance: 10 % (the bound); tyres slip a little.
    EXPECT_NEAR(fit_circle_radius_m(rear), expected_m, 0.1 * expected_m) << "steer " << steer << " rad";
    EXPECT_GT(world.state().yaw_rate_rad_s, 0.0) << "a positive steering angle turns left";
  }
}

TEST(WorldTest, BrakingFrom3MetresPerSecondStopsTheCar) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  World world(test::empty_scene(), car);
  world.reset({0.0, 0.0, 0.0});
  while (world.state().speed_m_s < 3.0) world.step(speed(3.2));
  const double x_brake_m = world.state().pose.x_m;
  VehicleControl brake;
  brake.brake = 1.0;
  int steps = 0;
  while (std::abs(world.state().speed_m_s) > 0.01 && steps < 500) {
    world.step(brake);
    ++steps;
  }
  const double stop_m = world.state().pose.x_m - x_brake_m;
  // No shorter than friction allows (v^2 / (2 mu g) = 0.46 m), no longer than 3 m.
  EXPECT_GT(stop_m, 9.0 / (2.0 * car.tyre_friction * 9.81) - 0.05);
  EXPECT_LT(stop_m, 3.0);
  for (int i = 0; i < 100; ++i) world.step(brake);
  EXPECT_LT(std::abs(world.state().speed_m_s), 0.01);
}

TEST(WorldTest, DrivingIntoAWallRaisesACollisionWithinOneStepOfContact) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  Scenario sc = test::empty_scene();
  const double wall_face_x_m = 25.0;
  sc.statics.push_back(test::wall_box("wall", {wall_face_x_m + 0.5, 0.0}, 0.0, 1.0, 20.0));
  World world(sc, car);
  world.reset({0.0, 0.0, 0.0});
  int contact_step = -1;
  int event_step = -1;
  double speed_at_contact = 0.0;
  for (int step = 1; step < 2000 && event_step < 0; ++step) {
    world.step(speed(3.0));
    const double front_m = world.state().pose.x_m + 0.5 * car.length_m;
    if (contact_step < 0 && front_m >= wall_face_x_m) {
      contact_step = step;
      speed_at_contact = world.state().speed_m_s;
    }
    if (world.events().collision) event_step = step;
  }
  ASSERT_GT(contact_step, 0);
  EXPECT_NEAR(speed_at_contact, 3.0, 0.1);
  EXPECT_LE(std::abs(event_step - contact_step), 1);
  EXPECT_EQ(world.events().collision_static, 0);
}

TEST(WorldTest, RunningOntoACurbIsACollision) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  Scenario sc = test::empty_scene();
  StaticBox curb = test::wall_box("curb", {10.15, 0.0}, 0.0, 0.3, 10.0);
  curb.kind = StaticKind::kCurb;  // 0.15 m: lower than the body's underside
  sc.statics.push_back(curb);
  World world(sc, car);
  world.reset({0.0, 0.0, 0.0});
  int steps = 0;
  while (!world.events().collision && steps++ < 1000) world.step(speed(1.0));
  ASSERT_TRUE(world.events().collision);
  EXPECT_EQ(world.events().collision_static, 0);
  // Within one step (2 cm at 1 m/s) of the bumper reaching the curb at x = 10.
  EXPECT_NEAR(world.state().pose.x_m + 0.5 * car.length_m, 10.0, 0.03);
}

TEST(WorldTest, SameInputsGiveBitwiseIdenticalTrajectories) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  Scenario sc = test::empty_scene();
  sc.statics.push_back(test::wall_box("wall", {14.0, 6.0}, 0.3, 1.0, 20.0));
  sc.statics.push_back(test::wall_box("car", {8.0, -4.0}, 1.2, 4.5, 1.8));
  auto run = [&](World& world) {
    world.reset({0.0, 0.0, 0.1});
    std::vector<double> trace;
    for (int i = 0; i < 600; ++i) {
      const double t = i * 0.02;
      world.step(speed(i < 300 ? 3.0 : -2.0, 0.5 * std::sin(t)));
      const VehicleState& s = world.state();
      trace.insert(trace.end(), {s.pose.x_m, s.pose.y_m, s.pose.heading_rad, s.speed_m_s, s.yaw_rate_rad_s});
    }
    return trace;
  };
  World a(sc, car);
  World b(sc, car);
  const std::vector<double> first = run(a);
  EXPECT_EQ(first, run(b));
  // A reused World (another scene in between) gives the same bytes too.
  b.set_scenario(test::empty_scene());
  run(b);
  b.set_scenario(sc);
  EXPECT_EQ(first, run(b));
}

TEST(WorldTest, WorldsOnTwoThreadsMatchOneThread) {
  const VehicleParams car = vehicle_preset("rarlap", "test");
  const Scenario sc = test::empty_scene();
  auto run = [&](double steer, std::vector<double>* out) {
    World world(sc, car);
    for (int i = 0; i < 400; ++i) {
      world.step(speed(2.0, steer));
      out->push_back(world.state().pose.x_m);
      out->push_back(world.state().pose.heading_rad);
    }
  };
  std::vector<double> serial_a, serial_b, threaded_a, threaded_b;
  run(0.3, &serial_a);
  run(-0.2, &serial_b);
  std::thread ta(run, 0.3, &threaded_a);
  std::thread tb(run, -0.2, &threaded_b);
  ta.join();
  tb.join();
  EXPECT_EQ(serial_a, threaded_a);
  EXPECT_EQ(serial_b, threaded_b);
}

TEST(WorldTest, MilestoneIsStickyAndLeavingTheLotIsOutOfBounds) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  Scenario sc = test::empty_scene(20.0);
  sc.milestone_m = {8.0, 0.0};
  sc.milestone_radius_m = 0.5;
  World world(sc, car);
  world.reset({0.0, 0.0, 0.0});
  bool seen_milestone_step = false;
  while (world.state().pose.x_m < 12.0) {
    world.step(speed(3.0));
    // The trigger fires when the footprint comes within 0.5 m (1 cm of slack).
    const double front_m = world.state().pose.x_m + 0.5 * car.length_m;
    if (front_m >= 8.0 - 0.5 + 0.01) seen_milestone_step = true;
    if (seen_milestone_step) {
      EXPECT_TRUE(world.events().milestone_reached);
    } else if (front_m < 8.0 - 0.5 - 0.01) {
      EXPECT_FALSE(world.events().milestone_reached);
    }
  }
  EXPECT_TRUE(world.events().milestone_reached);  // still set 4 m later
  EXPECT_FALSE(world.events().out_of_bounds);
  // The front corners cross x = 20 when the centre passes 20 - 2.3 m.
  while (world.state().pose.x_m + 0.5 * car.length_m < 20.0) {
    EXPECT_FALSE(world.events().out_of_bounds);
    world.step(speed(3.0));
  }
  EXPECT_TRUE(world.events().out_of_bounds);
  world.reset({0.0, 0.0, 0.0});
  EXPECT_FALSE(world.events().milestone_reached);  // a reset clears it
}

TEST(WorldTest, ACarStandingInTheSlotIsParked) {
  const VehicleParams car = vehicle_preset("passenger", "test");
  const Scenario sc = test::empty_scene();
  World world(sc, car);
  world.reset({0.0, -8.0, kPi / 2});
  VehicleControl hold;
  hold.brake = 1.0;
  for (int i = 0; i < 25; ++i) world.step(hold);
  EXPECT_TRUE(world.events().parked);
  EXPECT_NEAR(world.events().inside_fraction, 1.0, 1e-6);
  world.reset({0.0, -6.5, kPi / 2});  // 1.5 m out: the nose sticks out of the 5 m slot
  world.step(hold);
  EXPECT_FALSE(world.events().parked);
  EXPECT_NEAR(world.events().position_error_m, 1.5, 1e-3);
}

// ODE aborts the process on an argument it refuses unless its handler
// does not return: parkrl's throws, so the error reaches parkrl's error
// path (staging folders removed, exit status 1).
TEST(OdeRuntimeTest, AnArgumentOdeRefusesThrowsInsteadOfAborting) {
  ensure_ode_thread();
  dGeomID box = dCreateBox(nullptr, 1.0, 1.0, 1.0);
  try {
    dGeomBoxSetLengths(box, -0.04, 1.0, 1.0);
    ADD_FAILURE() << "ODE accepted a negative length";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("dGeomBoxSetLengths"), std::string::npos) << e.what();
  }
  dGeomDestroy(box);
}

TEST(AckermannTest, WheelsShareOneTurningCentre) {
  const double l = 2.75, t = 1.6;
  for (double steer : {-0.6, -0.2, 0.1, 0.4}) {
    const FrontWheelAngles a = ackermann_angles(steer, l, t);
    // cot(left) - cot(right) = -T/L for any steer (1e-12).
    EXPECT_NEAR(1.0 / std::tan(a.left_rad) - 1.0 / std::tan(a.right_rad), -t / l, 1e-12);
    EXPECT_GT(std::abs(steer > 0 ? a.left_rad : a.right_rad), std::abs(steer));  // inner wheel steers more
  }
}

}  // namespace
}  // namespace parkrl
