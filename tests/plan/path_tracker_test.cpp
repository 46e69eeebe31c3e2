// The tracker on a kinematic car with a rate-limited steering actuator: it
// follows a Reeds-Shepp path with cusps to its end, stops there, and flags
// a car pushed off the path.
#include "plan/path_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plan/planned_path.h"
#include "plan/rear_axle.h"
#include "scenario/vehicle_presets.h"

namespace parkrl {
namespace {

const VehicleParams kCar = vehicle_preset("passenger", "test");

// Body-centre poses of the Reeds-Shepp path between two body-centre poses.
std::vector<GearPose> centre_path(const Pose2& from, const Pose2& to, double radius_m) {
  auto rear = [&](const Pose2& c) { return rear_axle_pose(c, kCar.wheelbase_m); };
  auto centre = [&](const Pose2& r) { return body_centre_pose(r, kCar.wheelbase_m); };
  ReedsShepp rs(radius_m);
  std::vector<GearPose> poses;
  rs_sample(rear(from), rs.path(rear(from), rear(to)), radius_m, 0.05, &poses);
  std::vector<GearPose> out{{from, poses.front().gear}};
  for (const GearPose& g : poses) out.push_back({centre(g.pose), g.gear});
  return out;
}

// Kinematic bicycle about the rear axle, body-centre pose, first-order speed response.
struct KinematicCar {
  Pose2 centre;
  double speed_m_s = 0.0;
  double steer_rad = 0.0;
  void step(double steer_cmd, double speed_cmd, double dt) {
    const double ds = std::clamp(steer_cmd - steer_rad, -kCar.steer_rate_rad_s * dt, kCar.steer_rate_rad_s * dt);
    steer_rad += ds;
    speed_m_s += std::clamp(speed_cmd - speed_m_s, -1.0 * dt, 1.0 * dt);  // 1 m/s^2
    const int n = 10;
    for (int i = 0; i < n; ++i) {
      const double h = 0.5 * kCar.wheelbase_m;
      double rx = centre.x_m - h * std::cos(centre.heading_rad), ry = centre.y_m - h * std::sin(centre.heading_rad);
      double th = centre.heading_rad;
      const double d = speed_m_s * dt / n;
      rx += d * std::cos(th);
      ry += d * std::sin(th);
      th += d * std::tan(steer_rad) / kCar.wheelbase_m;
      centre = {rx + h * std::cos(th), ry + h * std::sin(th), wrap_angle_rad(th)};
    }
  }
};

TEST(PathTracker, FollowsAPathWithCuspsToItsEnd) {
  const double radius_m = kCar.wheelbase_m / std::tan(0.9 * kCar.max_steer_rad);
  const Pose2 start{0, 0, 0}, goal{2.0, -4.0, kPi / 2};  // needs reversing
  const std::vector<GearPose> path = centre_path(start, goal, radius_m);
  ASSERT_GE(count_cusps(path), 1);
  PathTracker tracker(kCar);
  tracker.set_path(path);
  EXPECT_GE(tracker.segments(), 2);
  KinematicCar car{start};
  double worst_lateral_m = 0.0;
  bool done = false;
  for (int t = 0; t < 600 && !done; ++t) {
    const TrackerCommand c = tracker.command(car.centre, car.speed_m_s, car.steer_rad, 0.1);
    done = c.done;
    if (!done) worst_lateral_m = std::max(worst_lateral_m, std::abs(c.lateral_error_m));
    EXPECT_FALSE(c.off_track);
    car.step(c.steer_rad, c.speed_m_s, 0.1);
  }
  ASSERT_TRUE(done);
  EXPECT_LT((car.centre.position() - goal.position()).norm(), 0.1);
  EXPECT_LT(std::abs(wrap_angle_rad(car.centre.heading_rad - goal.heading_rad)), deg_to_rad(3.0));
  EXPECT_LT(worst_lateral_m, 0.2);
}

TEST(PathTracker, FlagsACarFarOffThePath) {
  const std::vector<GearPose> path = centre_path({0, 0, 0}, {10, 0, 0}, 5.0);
  PathTracker tracker(kCar);
  tracker.set_path(path);
  EXPECT_FALSE(tracker.command({0.5, 0.1, 0.0}, 0.0, 0.0, 0.1).off_track);
  EXPECT_TRUE(tracker.command({1.0, 1.0, 0.0}, 0.0, 0.0, 0.1).off_track);
}

// The preview a learner sees: on a straight 10 m path, the route 1 m ahead
// of the car's progress is 1 m further along, clamped at the end.
TEST(PathTracker, PreviewsTheRouteAheadOfTheCar) {
  const std::vector<GearPose> path = centre_path({0, 0, 0}, {10, 0, 0}, 5.0);
  PathTracker tracker(kCar);
  tracker.set_path(path);
  tracker.command({3.0, 0.0, 0.0}, 1.0, 0.0, 0.1);
  const double rear_x = 3.0 - 0.5 * kCar.wheelbase_m;
  EXPECT_NEAR(tracker.rear_ahead(0.0).x_m, rear_x, 0.03);
  EXPECT_NEAR(tracker.rear_ahead(1.0).x_m, rear_x + 1.0, 0.03);
  EXPECT_NEAR(tracker.rear_ahead(1.0).y_m, 0.0, 1e-6);
  EXPECT_NEAR(tracker.rear_ahead(100.0).x_m, 10.0 - 0.5 * kCar.wheelbase_m, 1e-6);
  const PathTracker::Preview p = tracker.preview();
  EXPECT_EQ(p.gear, 1);
  EXPECT_TRUE(p.last_segment);
  EXPECT_NEAR(p.remaining_m, 7.0, 0.03);
}

// Past a cusp, for the speed planning: the lengths still to drive segment
// by segment, and where the car will be in the segment after the cusp.
TEST(PathTracker, PreviewsTheRouteBeyondACusp) {
  // 5 m forwards along x, then 3 m back: one cusp at x = 5 (body centre).
  std::vector<GearPose> path;
  for (int i = 0; i <= 100; ++i) path.push_back({{0.05 * i, 0.0, 0.0}, 1});
  for (int i = 99; i >= 40; --i) path.push_back({{0.05 * i, 0.0, 0.0}, -1});
  PathTracker tracker(kCar);
  tracker.set_path(path);
  tracker.command({1.0, 0.0, 0.0}, 1.0, 0.0, 0.1);
  const std::vector<double> lengths = tracker.segment_lengths_ahead_m();
  ASSERT_EQ(lengths.size(), 2u);
  EXPECT_NEAR(lengths[0], 4.0, 0.03);
  EXPECT_NEAR(lengths[1], 3.0, 1e-6);
  const double half_wheelbase_m = 0.5 * kCar.wheelbase_m;
  EXPECT_NEAR(tracker.rear_ahead(6.0).x_m, 5.0 - half_wheelbase_m, 1e-6) << "clamped at the cusp";
  EXPECT_NEAR(tracker.rear_beyond(2.0).x_m, 3.0 - half_wheelbase_m, 0.03) << "before the cusp, as rear_ahead";
  EXPECT_NEAR(tracker.rear_beyond(6.0).x_m, 3.0 - half_wheelbase_m, 0.03) << "2 m back from the cusp";
  EXPECT_NEAR(tracker.rear_beyond(100.0).x_m, 2.0 - half_wheelbase_m, 1e-6) << "clamped at the goal";
}

// A car standing 20 cm short of a cusp goes on to the next segment with a
// standing tolerance of 30 cm, and is driven on to the cusp without one.
TEST(PathTracker, StandingToleranceEndsASegmentShortOfItsEnd) {
  // 5 m forwards along x, then 5 m back: one cusp at x = 5 (body centre).
  std::vector<GearPose> path;
  for (int i = 0; i <= 100; ++i) path.push_back({{0.05 * i, 0.0, 0.0}, 1});
  for (int i = 99; i >= 0; --i) path.push_back({{0.05 * i, 0.0, 0.0}, -1});
  const Pose2 short_of_cusp{4.8, 0.0, 0.0};
  for (double tolerance : {0.03, 0.3}) {
    TrackerConfig config;
    config.standing_tolerance_m = tolerance;
    PathTracker tracker(kCar, config);
    tracker.set_path(path);
    TrackerCommand cmd;
    for (int i = 0; i < 5; ++i) cmd = tracker.command(short_of_cusp, 0.0, 0.0, 0.1);
    if (tolerance > 0.2) {
      EXPECT_EQ(tracker.preview().gear, -1) << "the next segment, backwards";
    } else {
      EXPECT_GT(cmd.speed_m_s, 0.0) << "still short of the cusp: creep on";
      EXPECT_EQ(tracker.preview().gear, 1);
      EXPECT_NEAR(tracker.preview().remaining_m, 0.2, 0.03);
    }
  }
}

// The most the heading lags the path on a forward arc whose curvature dips
// for 0.6 m (one primitive at a smaller steering angle, as Hybrid A* plans
// them) and comes back, at the tight speed.
double worst_heading_error_rad(const TrackerConfig& config) {
  const double k_lock = std::tan(0.92 * kCar.max_steer_rad) / kCar.wheelbase_m;
  std::vector<GearPose> path;
  Pose2 rear{0.0, 0.0, 0.0};
  const double step_m = 0.05;
  for (int i = 0; i <= 100; ++i) {  // 3 m at lock, 0.6 m at half of it, 2 m at lock
    path.push_back({body_centre_pose(rear, kCar.wheelbase_m), 1});
    const double kappa = (i >= 60 && i < 72) ? 0.5 * k_lock : k_lock;
    rear = {rear.x_m + step_m * std::cos(rear.heading_rad), rear.y_m + step_m * std::sin(rear.heading_rad),
            wrap_angle_rad(rear.heading_rad + step_m * kappa)};
  }
  PathTracker tracker(kCar, config);
  tracker.set_path(path);
  KinematicCar car{path.front().pose};
  car.steer_rad = 0.92 * kCar.max_steer_rad;
  double worst_rad = 0.0;
  for (int t = 0; t < 300; ++t) {
    const TrackerCommand c = tracker.command(car.centre, car.speed_m_s, car.steer_rad, 0.1);
    if (c.done) break;
    worst_rad = std::max(worst_rad, std::abs(c.heading_error_rad));
    car.step(c.steer_rad, c.speed_m_s, 0.1);
  }
  return worst_rad;
}

// With the wheels turning at 1 rad/s, a preview of 0.3 m + 0.3 s steers to
// the dip long before the path does and the heading falls behind by about
// 2.5 degrees (the front corner then swings 0.2 m across); 0.1 m + 0.15 s
// (the planner controller's) keeps it within about 1.3.
TEST(PathTracker, AShortPreviewKeepsTheHeadingAcrossADipInCurvature) {
  TrackerConfig long_preview;
  long_preview.cruise_forward_m_s = 0.45;
  TrackerConfig short_preview = long_preview;
  short_preview.preview_m = 0.1;
  short_preview.preview_s = 0.15;
  const double long_rad = worst_heading_error_rad(long_preview);
  const double short_rad = worst_heading_error_rad(short_preview);
  EXPECT_GT(long_rad, deg_to_rad(2.0)) << short_rad;
  EXPECT_LT(short_rad, deg_to_rad(1.6)) << short_rad;
}

}  // namespace
}  // namespace parkrl
