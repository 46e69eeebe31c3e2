// The action mask from the rays: free travel along an arc against sensed
// hits, the speed cap it gives, and the env that drives with it.
#include "env/action_mask.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rng.h"

#include "env/parking_env.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

// A scan whose hits are the given car-frame points (the body centre at the origin).
Scan scan_of(const std::vector<Vec2>& hits) {
  Scan s;
  s.max_range_m = 10.0;
  for (const Vec2& p : hits) {
    s.point_car_m.emplace_back(p.x(), p.y(), 0.5);
    s.range_m.push_back(p.norm());
    s.hit_static.push_back(0);
  }
  // A ray that hit nothing: its end point must not count.
  s.point_car_m.emplace_back(1.0, 0.0, 0.5);
  s.range_m.push_back(10.0);
  s.hit_static.push_back(-1);
  return s;
}

// A wall across the car's path, `gap_m` ahead of the front bumper.
std::vector<Vec2> wall_ahead(const VehicleParams& v, double gap_m) {
  std::vector<Vec2> pts;
  for (double y = -3.0; y <= 3.0; y += 0.05) pts.emplace_back(0.5 * v.length_m + gap_m, y);
  return pts;
}

// The masked speed of a command from a car with its wheels at `current_steer_rad`.
double masked_speed(const Scan& scan, const VehicleParams& v, const ActionMaskConfig& mask, double current_steer_rad,
                    double steer_rad, double current_speed_m_s, double speed_m_s) {
  return masked_command(scan, v, mask, current_steer_rad, current_speed_m_s, steer_rad, speed_m_s, 0.1).speed_m_s;
}

TEST(ActionMaskTest, FreeTravelStopsTheMarginShortOfAWallAhead) {
  const VehicleParams v;
  const ActionMaskConfig mask;  // margin 0.1 m, sampled every 0.05 m
  const Scan wall = scan_of(wall_ahead(v, 1.0));
  EXPECT_NEAR(free_travel_m(wall, v, 0.0, +1.0, mask), 0.9, mask.step_m + 1e-9);
  EXPECT_DOUBLE_EQ(free_travel_m(wall, v, 0.0, -1.0, mask), mask.horizon_m);  // backwards: nothing
  EXPECT_DOUBLE_EQ(free_travel_m(scan_of({}), v, 0.3, +1.0, mask), mask.horizon_m);
}

// The free travel from its definition, every hit's clearance at every
// sample written out plainly: the mask's search, which stops at the first
// hit below the floor and skips hypot where an axis gap decides, must give
// the same arc length to the bit on random scans, hits inside the
// footprint and hits at the margin included.
double free_travel_by_definition(const Scan& scan, const VehicleParams& v, double steer_rad, double direction,
                                 const ActionMaskConfig& mask) {
  auto clearance = [&](double x, double y, double heading) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < scan.point_car_m.size(); ++i) {
      if (!scan.hit(i)) continue;
      const double px = scan.point_car_m[i].x() - x, py = scan.point_car_m[i].y() - y;
      const double c = std::cos(heading), s = std::sin(heading);
      const double dx = std::abs(c * px + s * py) - 0.5 * v.length_m, dy = std::abs(-s * px + c * py) - 0.5 * v.width_m;
      best = std::min(best, dx <= 0.0 && dy <= 0.0 ? std::max(dx, dy) : std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)));
    }
    return best;
  };
  const double floor = std::min(mask.margin_m, clearance(0.0, 0.0, 0.0) - 1e-3);
  const double k = std::tan(std::clamp(steer_rad, -v.max_steer_rad, v.max_steer_rad)) / v.wheelbase_m;
  const double h = 0.5 * v.wheelbase_m;
  const int samples = static_cast<int>(std::ceil(mask.horizon_m / mask.step_m));
  for (int i = 1; i <= samples; ++i) {
    const double d = (direction >= 0.0 ? 1.0 : -1.0) * std::min(i * mask.step_m, mask.horizon_m);
    const double theta = k * d;
    const double x = std::abs(k) > 1e-9 ? std::sin(theta) / k : d;
    const double y = std::abs(k) > 1e-9 ? (1.0 - std::cos(theta)) / k : 0.5 * k * d * d;
    if (clearance(-h + x + h * std::cos(theta), y + h * std::sin(theta), theta) < floor) return (i - 1) * mask.step_m;
  }
  return mask.horizon_m;
}

TEST(ActionMaskTest, FreeTravelIsItsDefinitionOnRandomScans) {
  const VehicleParams v;
  ActionMaskConfig mask;
  Rng rng(17);
  int stopped_short = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec2> hits;
    const int n = 1 + static_cast<int>(rng.uniform_index(40));
    const double spread_m = rng.uniform(1.5, 6.0);  // some scans reach inside the footprint
    for (int i = 0; i < n; ++i) hits.emplace_back(rng.uniform(-spread_m, spread_m), rng.uniform(-spread_m, spread_m));
    mask.margin_m = rng.uniform(0.0, 0.3);
    const Scan scan = scan_of(hits);
    const double steer = rng.uniform(-1.2, 1.2) * v.max_steer_rad, direction = rng.uniform01() < 0.5 ? 1.0 : -1.0;
    const double travel = free_travel_m(scan, v, steer, direction, mask);
    EXPECT_EQ(travel, free_travel_by_definition(scan, v, steer, direction, mask)) << "trial " << trial;
    stopped_short += travel < mask.horizon_m;
  }
  EXPECT_GT(stopped_short, 50);  // the hits do block many of the arcs
  EXPECT_LT(stopped_short, 290);
}

TEST(ActionMaskTest, TheSpeedCapIsWhatTheCarCanBrakeFromWithinTheFreeTravel) {
  const VehicleParams v;
  const ActionMaskConfig mask;
  const Scan wall = scan_of(wall_ahead(v, 1.0));
  const double cap = masked_speed(wall, v, mask, 0.0, 0.0, 0.0, 2.5);
  EXPECT_NEAR(cap, std::sqrt(2.0 * mask.brake_m_s2 * 0.9), 0.1);
  EXPECT_LT(cap, 2.5);
  // A slow command within the cap passes; backwards is free; a stop stays a stop.
  EXPECT_DOUBLE_EQ(masked_speed(wall, v, mask, 0.0, 0.0, 0.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(masked_speed(wall, v, mask, 0.0, 0.0, 0.0, -2.5), -2.5);
  EXPECT_DOUBLE_EQ(masked_speed(wall, v, mask, 0.0, 0.0, 0.0, 0.0), 0.0);
  // Moving at 2 m/s already eats 0.2 m of the travel within the decision.
  EXPECT_LT(masked_speed(wall, v, mask, 0.0, 0.0, 2.0, 2.5), cap - 0.1);
  // Inside the margin: a stop.
  EXPECT_DOUBLE_EQ(masked_speed(scan_of(wall_ahead(v, 0.05)), v, mask, 0.0, 0.0, 0.0, 2.5), 0.0);
}

TEST(ActionMaskTest, ACarBesideAnObstacleMayDriveAlongItButNotTurnIntoIt) {
  const VehicleParams v;
  const ActionMaskConfig mask;
  // A parked car's side 5 cm off the left flank, over the whole length.
  std::vector<Vec2> side;
  for (double x = -2.0; x <= 2.0; x += 0.1) side.emplace_back(x, 0.5 * v.width_m + 0.05);
  const Scan scan = scan_of(side);
  EXPECT_DOUBLE_EQ(free_travel_m(scan, v, 0.0, +1.0, mask), mask.horizon_m);
  EXPECT_LT(free_travel_m(scan, v, +v.max_steer_rad, +1.0, mask), 0.2);  // full lock to the left
  EXPECT_DOUBLE_EQ(masked_speed(scan, v, mask, 0.0, +v.max_steer_rad, 0.0, 1.0), 0.0);
  // The commanded angle is not reached at once: the actuator's own arc counts too.
  EXPECT_DOUBLE_EQ(masked_speed(scan, v, mask, +v.max_steer_rad, 0.0, 0.0, 1.0), 0.0);
}

TEST(ActionMaskTest, ARedirectTakesTheNearestFreeArcAndTheOtherGearLast) {
  const VehicleParams v;
  ActionMaskConfig mask;
  mask.redirect = true;
  // A wall 0.05 m ahead: every forward arc is blocked, so the command reverses, at the redirect speed.
  const Scan wall = scan_of(wall_ahead(v, 0.05));
  MaskedCommand m = masked_command(wall, v, mask, 0.0, 0.0, 0.2, 2.0, 0.1);
  EXPECT_TRUE(m.redirected);
  EXPECT_DOUBLE_EQ(m.speed_m_s, -mask.redirect_speed_m_s);
  EXPECT_NEAR(m.steer_rad, 0.2, v.max_steer_rad / (mask.arcs - 1));  // the nearest of the 21 angles
  // A free arc is left as it is.
  m = masked_command(scan_of({}), v, mask, 0.0, 0.0, 0.2, 2.0, 0.1);
  EXPECT_FALSE(m.redirected);
  EXPECT_DOUBLE_EQ(m.speed_m_s, 2.0);
  EXPECT_DOUBLE_EQ(m.steer_rad, 0.2);
  // A car beside the left flank, wheels straight, asking for full lock left: a forward arc further right.
  std::vector<Vec2> side;
  for (double x = -2.0; x <= 2.0; x += 0.1) side.emplace_back(x, 0.5 * v.width_m + 0.05);
  m = masked_command(scan_of(side), v, mask, 0.0, 0.0, v.max_steer_rad, 1.0, 0.1);
  EXPECT_TRUE(m.redirected);
  EXPECT_GT(m.speed_m_s, 0.0);
  EXPECT_LT(m.steer_rad, v.max_steer_rad);
  EXPECT_GE(free_travel_m(scan_of(side), v, m.steer_rad, +1.0, mask), mask.min_travel_m);
  // Boxed in front and back: a stop.
  std::vector<Vec2> box = wall_ahead(v, 0.05);
  for (double y = -3.0; y <= 3.0; y += 0.05) box.emplace_back(-0.5 * v.length_m - 0.05, y);
  m = masked_command(scan_of(box), v, mask, 0.0, 0.0, 0.0, 1.0, 0.1);
  EXPECT_DOUBLE_EQ(m.speed_m_s, 0.0);
  // Without redirect the blocked command is a stop.
  mask.redirect = false;
  EXPECT_DOUBLE_EQ(masked_speed(wall, v, mask, 0.0, 0.2, 0.0, 2.0), 0.0);
}

TEST(ActionMaskTest, TheSpeedMarginKeepsAFastCarFurtherBack) {
  const VehicleParams v;
  ActionMaskConfig mask;  // margin 0.1 m, brake 2.5 m/s^2, sampled every 0.05 m
  const Scan wall = scan_of(wall_ahead(v, 1.02));  // off the 0.05 m samples
  const double moving_m_s = 2.0;
  // Without it: 0.9 m free, 0.2 m of it this decision's drift (masked_speed's period is 0.1 s).
  EXPECT_NEAR(masked_speed(wall, v, mask, 0.0, 0.0, moving_m_s, 2.5), std::sqrt(2.0 * 2.5 * (0.9 - 0.2)), 0.02);
  // 0.1 s: 0.2 m more margin at 2 m/s, so 0.7 m free.
  mask.speed_margin_s = 0.1;
  EXPECT_NEAR(masked_speed(wall, v, mask, 0.0, 0.0, moving_m_s, 2.5), std::sqrt(2.0 * 2.5 * (0.7 - 0.2)), 0.02);
  // A standing car keeps the margin at rest.
  EXPECT_NEAR(masked_speed(wall, v, mask, 0.0, 0.0, 0.0, 2.5), std::sqrt(2.0 * 2.5 * 0.9), 0.02);
}

TEST(ActionMaskTest, TheSlotMarginHoldsOnlyNearTheTargetSlot) {
  ActionMaskConfig mask;  // margin 0.1 m, no slot margin
  ScenarioTarget slot;    // a parallel slot: x in [7, 13], y in [0.75, 3.25], entered from its long side at y = 0.75
  slot.box = {{10.0, 2.0}, 0.0, 6.0, 2.5};
  slot.aisle_end_m = {10.0, 0.75};
  slot.goal_headings_rad = {0.0};
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {10.0, 2.0, 0.0}).margin_m, 0.1);  // off unless set
  mask.slot_margin_m = 0.03;
  mask.slot_within_m = 1.5;
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {10.0, 2.0, 0.0}).margin_m, 0.03);   // inside
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {14.4, 2.0, 1.0}).margin_m, 0.03);   // 1.4 m beyond its end
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {10.0, -0.65, 0.0}).margin_m, 0.03);  // 1.4 m off its side
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {10.0, -0.85, 0.0}).margin_m, 0.1);   // 1.6 m off its side
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {14.6, 2.0, 0.0}).margin_m, 0.1);    // 1.6 m beyond its end
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {13.0, -1.0, 0.0}).margin_m, 0.1);   // 1.75 m off its corner's side
  // Nothing else changes.
  const ActionMaskConfig near = mask_near_slot(mask, slot, {10.0, 2.0, 0.0});
  EXPECT_EQ(near.redirect, mask.redirect);
  EXPECT_DOUBLE_EQ(near.min_travel_m, mask.min_travel_m);
  EXPECT_DOUBLE_EQ(near.slot_margin_m, mask.slot_margin_m);
  EXPECT_DOUBLE_EQ(near.speed_margin_s, mask.speed_margin_s);
  // The slot's speed margin, when set, holds where its margin does.
  mask.speed_margin_s = 0.01;
  mask.slot_speed_margin_s = 0.05;
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {10.0, 2.0, 0.0}).speed_margin_s, 0.05);
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {14.6, 2.0, 0.0}).speed_margin_s, 0.01);
  // Only at a parallel slot: the same box as a bay entered from its short side keeps the margin.
  mask.slot_margin_parallel_only = true;
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, slot, {10.0, 2.0, 0.0}).margin_m, 0.03);
  ScenarioTarget bay = slot;
  bay.aisle_end_m = {7.0, 2.0};
  EXPECT_TRUE(is_parallel_slot(slot));
  EXPECT_FALSE(is_parallel_slot(bay));
  EXPECT_DOUBLE_EQ(mask_near_slot(mask, bay, {10.0, 2.0, 0.0}).margin_m, 0.1);
}

TEST(ActionMaskTest, TheEnvWithTheMaskDrivesFullSpeedAtFullLockWithoutACrash) {
  const auto sampler = std::make_shared<GeneratorSampler>(
      std::make_shared<const ScenarioGenerator>(load_scenario_spec(test::source_path("scenarios/bay.yaml"))));
  const float go[2] = {1.0f, 1.0f};
  for (const int mode : {0, 1, 2}) {  // no mask, the speed cap, the cap and redirects
    const bool masked = mode > 0;
    EnvConfig cfg;
    cfg.max_steps = 300;
    cfg.sensor = "lidar120";
    cfg.action_mask.enabled = masked;
    cfg.action_mask.redirect = mode == 2;
    ParkingEnv env(cfg, sampler, 3);
    std::vector<float> obs(env.spec().observation_size);
    env.reset(obs.data());
    const Pose2 start = env.world().state().pose;
    StepResult r;
    double farthest_m = 0.0;
    for (int i = 0; i < cfg.max_steps && !r.terminated && !r.truncated; ++i) {
      r = env.step(go, obs.data());
      farthest_m = std::max(farthest_m, (env.world().state().pose.position() - start.position()).norm());
    }
    // Unmasked, this is the crash of ParkingEnvTest; masked, the car moves and stops short.
    EXPECT_EQ(r.info.collision, !masked) << "mode " << mode;
    if (masked) {
      EXPECT_TRUE(r.truncated);
      EXPECT_GT(farthest_m, 1.0);
    }
  }
}

}  // namespace
}  // namespace parkrl
