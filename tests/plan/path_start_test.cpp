// start.mode path: the car starts on the planner's path from the lane start
// that start.mode lane would draw from the same seed, `path_remaining` of
// its length short of the goal. At 1 it is that lane start, at 0 parked, in
// between a pose of that very path, clear of every static; the same seed
// gives the same start, and a generator without the planner refuses the mode.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "plan/checked_generator.h"
#include "plan/hybrid_astar.h"
#include "scenario/spec_yaml.h"
#include "scenario/vehicle_presets.h"
#include "test_paths.h"

namespace parkrl {
namespace {

ScenarioSpec tier_spec(const std::string& tier, const std::string& start_yaml) {
  return load_scenario_spec_with(test::source_path("scenarios/" + tier + ".yaml"), "start: " + start_yaml, "test");
}

ScenarioSpec path_spec(const std::string& tier, double remaining) {
  return tier_spec(tier, "{mode: path, path_remaining: [" + std::to_string(remaining) + ", " +
                             std::to_string(remaining) + "]}");
}

// The tier's own lane start (its start block with the mode said again).
ScenarioSpec lane_spec(const std::string& tier) { return tier_spec(tier, "{mode: lane}"); }

void expect_same_pose(const Pose2& a, const Pose2& b, const std::string& what) {
  EXPECT_NEAR(a.x_m, b.x_m, 1e-9) << what;
  EXPECT_NEAR(a.y_m, b.y_m, 1e-9) << what;
  EXPECT_NEAR(a.heading_rad, b.heading_rad, 1e-9) << what;
}

class PathStartTest : public ::testing::TestWithParam<const char*> {};

TEST_P(PathStartTest, StartsOnThePlannersPathFromTheLaneStart) {
  const std::string tier = GetParam();
  const auto lane = make_generator(lane_spec(tier));
  const auto whole = make_generator(path_spec(tier, 1.0));
  const auto half = make_generator(path_spec(tier, 0.5));
  const auto parked = make_generator(path_spec(tier, 0.0));
  for (uint64_t seed : {3, 4}) {
    const std::string what = tier + " seed " + std::to_string(seed);
    const Scenario from_lane = lane->generate(seed);
    const PlanResult plan = HybridAStar(from_lane, vehicle_preset(from_lane.vehicle.preset, from_lane.spec_name),
                                        [] {
                                          PlannerConfig c;
                                          c.max_expansions = FeasibilitySpec{}.max_expansions;
                                          c.max_time_s = 1e9;
                                          return c;
                                        }())
                                 .plan(from_lane.start);
    ASSERT_TRUE(plan.found) << what << ": " << plan.why_not;
    const std::vector<GearPose>& poses = plan.path.poses;

    expect_same_pose(whole->generate(seed).start, from_lane.start, what + ", all of the path left");
    const Scenario mid = half->generate(seed);
    expect_same_pose(mid.start, poses[static_cast<size_t>(std::lround(0.5 * (poses.size() - 1)))].pose,
                     what + ", half of the path left");
    const VehicleParams car = vehicle_preset(mid.vehicle.preset, mid.spec_name);
    const OrientedBox mid_box{mid.start.position(), mid.start.heading_rad, car.length_m, car.width_m};
    for (const StaticBox& s : mid.statics) EXPECT_FALSE(overlaps(mid_box, s.box)) << what << " hits " << s.id;

    const Scenario end = parked->generate(seed);
    const OrientedBox end_box{end.start.position(), end.start.heading_rad, car.length_m, car.width_m};
    EXPECT_GE(intersection_area_m2(end_box, end.target.box) / end_box.area_m2(), 0.95) << what;
    expect_same_pose(half->generate(seed).start, mid.start, what + ", the same seed again");
  }
}

INSTANTIATE_TEST_SUITE_P(Tiers, PathStartTest, ::testing::Values("angled", "parallel_normal"));

TEST(PathStart, AGeneratorWithoutThePlannerRefusesTheModeAtItsLine) {
  const std::string text = "name: angled_path\nlot: {dir: " + test::source_path("sumo_net/angled") +
                           "}\ntarget: {choose: any_free}\nstart: {mode: path, path_remaining: [0.2, 0.6]}\n";
  const ScenarioSpec spec = parse_scenario_spec(text, "angled_path.yaml");
  try {
    ScenarioGenerator generator(spec);
    FAIL() << "a path start without the planner was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "angled_path.yaml:4: key 'start.mode': path needs the planner, which this command does not install");
  }
  EXPECT_NO_THROW(make_generator(spec)->generate(1));
}

TEST(PathStart, ARemainingShareOutsideZeroToOneIsRefused) {
  EXPECT_THROW(tier_spec("angled", "{mode: path, path_remaining: [0.2, 1.5]}"), InputError);
  EXPECT_THROW(tier_spec("angled", "{mode: path, path_remaining: [-0.1, 0.5]}"), InputError);
}

}  // namespace
}  // namespace parkrl
