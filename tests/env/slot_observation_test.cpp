// The `slot` observation: the target's corners and the last stop in the car
// frame, and the same features for a slot whichever way its SUMO space
// points (slot_facing_in). A bay whose box points out of it reads as the
// same bay pointing in; on every tier the slot faces the way the car parks
// forwards (a parallel slot: its lane's direction), and the bay tiers'
// boxes, which already point in, are left as they are.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "env/observation.h"
#include "plan/checked_generator.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

// The 30 floats of the slot layout over 10 rays that see nothing, for the
// car at (1, 2) heading +y, standing still, with its last stop `last_stop`.
std::vector<float> slot_observation(const ScenarioTarget& target, const Pose2& last_stop) {
  VehicleState state;
  state.pose = {1.0, 2.0, kPi / 2};
  Scan scan;
  scan.max_range_m = 10.0;
  scan.range_m.assign(10, 10.0);
  const VehicleParams car;
  const EnvConfig cfg;
  const double previous[2] = {0.0, 0.0};
  std::vector<float> out(30);
  build_observation(ObservationKind::kSlot, ObservationInput{&state, &target, &scan, &car, &cfg, previous, 2, &last_stop},
                    out.data());
  return out;
}

// A slot 5 x 2.5 m centred 4 m ahead of that car, its axis along the car's,
// its aisle end on the near short side.
ScenarioTarget bay_ahead() {
  ScenarioTarget target;
  target.box = OrientedBox{Vec2(1.0, 6.0), kPi / 2, 5.0, 2.5};
  target.goal_headings_rad = {kPi / 2};
  target.aisle_end_m = Vec2(1.0, 3.5);
  return target;
}

TEST(SlotObservation, PutsTheSlotCornersInTheCarFrame) {
  EXPECT_EQ(observation_size(ObservationKind::kSlot, 120, 2), observation_size(ObservationKind::kEgo, 120, 2) + 12);
  std::vector<float> lo, hi;
  observation_bounds(ObservationKind::kSlot, 10, 2, 20.0, &lo, &hi);
  ASSERT_EQ(lo.size(), 30u);
  const Pose2 last_stop{3.0, 2.0, 0.0};  // 2 m to the car's right, facing +x: 90 degrees to its right
  const std::vector<float> out = slot_observation(bay_ahead(), last_stop);
  // Front-left, rear-left, rear-right, front-right of the slot, / 10 m;
  // then the last stop: x, y / 10 m, cos and sin of its relative heading.
  const float expected[12] = {0.65f, 0.125f, 0.15f, 0.125f, 0.15f, -0.125f, 0.65f, -0.125f, 0.0f, -0.2f, 0.0f, -1.0f};
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(out[18 + k], expected[k], 1e-6) << "slot feature " << k;
  EXPECT_NEAR(out[0], 4.0 / EnvConfig{}.max_target_distance_m, 1e-6) << "the ego part stays first";
}

TEST(SlotObservation, ABayPointingOutReadsAsTheSameBayPointingIn) {
  const ScenarioTarget in = bay_ahead();
  ScenarioTarget out = in;
  out.box.heading_rad = -kPi / 2;
  const Pose2 here{1.0, 2.0, kPi / 2};
  const std::vector<float> a = slot_observation(in, here);
  const std::vector<float> b = slot_observation(out, here);
  for (size_t k = 18; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-6) << "feature " << k;
  EXPECT_NEAR(a[18], 0.65f, 1e-6) << "the first corner is the slot's far left one";
}

TEST(SlotObservation, AParallelSlotFacesItsFirstGoalHeading) {
  ScenarioTarget t;
  t.box = OrientedBox{Vec2(0.0, 3.0), kPi, 6.0, 2.2};
  t.aisle_end_m = Vec2(0.0, 1.9);  // the long side by the lane
  t.goal_headings_rad = {0.0};
  EXPECT_NEAR(slot_facing_in(t).heading_rad, 0.0, 1e-12);
  t.goal_headings_rad = {kPi};
  EXPECT_NEAR(std::abs(slot_facing_in(t).heading_rad), kPi, 1e-12);
}

class SlotFacingInTiers : public ::testing::TestWithParam<const char*> {};

TEST_P(SlotFacingInTiers, TheSlotFacesTheWayTheCarParksForwards) {
  const std::string tier = GetParam();
  const auto generator = make_generator(load_scenario_spec(test::source_path("scenarios/" + tier + ".yaml")));
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const Scenario sc = generator->generate(seed);
    const OrientedBox faced = slot_facing_in(sc.target);
    // Forwards into a bay, or along the lane into a parallel slot: the
    // first goal heading of a forward or an either tier, and of a reverse
    // parallel tier.
    EXPECT_NEAR(std::cos(faced.heading_rad - sc.target.goal_headings_rad.front()), 1.0, 1e-9)
        << tier << " seed " << seed;
    if (tier.rfind("bay", 0) == 0) {
      EXPECT_EQ(faced.heading_rad, sc.target.box.heading_rad) << tier << " seed " << seed << ": a bay already faces in";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tiers, SlotFacingInTiers,
                         ::testing::Values("bay", "bay_complex", "bay_sumo", "angled", "parallel_normal",
                                           "heldout_street", "heldout_curb", "heldout_curb_kerbed", "heldout_yard"));

}  // namespace
}  // namespace parkrl
