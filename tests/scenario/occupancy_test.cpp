// Occupancy draws: exact counts, patterns, probabilities and SUMO snapshots
// give the parked cars they promise.
#include "scenario/occupancy.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace parkrl {
namespace {

int occupied(const std::vector<SlotOccupancy>& o) {
  return static_cast<int>(std::count_if(o.begin(), o.end(), [](const SlotOccupancy& s) { return s.occupied; }));
}

TEST(Occupancy, ExactCountsFillThatManyDistinctSlots) {
  OccupancySpec spec;
  spec.count = Range{7, 7};
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    EXPECT_EQ(occupied(draw_occupancy(spec, 10, {}, rng)), 7) << "seed " << seed;
  }
  spec.count = Range{30, 30};  // more cars than slots: every slot, no more
  Rng rng(1);
  EXPECT_EQ(occupied(draw_occupancy(spec, 10, {}, rng)), 10);
}

TEST(Occupancy, PatternsAndProbabilities) {
  OccupancySpec spec;
  spec.source = OccupancySource::kPattern;
  spec.pattern = "X.?X";
  spec.probability = 0.0;  // '?' never occupied
  Rng rng(3);
  const std::vector<SlotOccupancy> o = draw_occupancy(spec, 4, {}, rng);
  EXPECT_TRUE(o[0].occupied);
  EXPECT_FALSE(o[1].occupied);
  EXPECT_FALSE(o[2].occupied);
  EXPECT_TRUE(o[3].occupied);
  // Random with probability 0.3 over 10,000 slots: 3000 +- 4 sigma (sigma 46).
  OccupancySpec random;
  random.probability = 0.3;
  Rng r(4);
  EXPECT_NEAR(occupied(draw_occupancy(random, 10000, {}, r)), 3000, 184);
  OccupancySpec none;
  none.source = OccupancySource::kNone;
  EXPECT_EQ(occupied(draw_occupancy(none, 50, {}, r)), 0);
}

TEST(Occupancy, SumoSnapshotsKeepTheVehicleTheyRecorded) {
  OccupancySpec spec;
  spec.source = OccupancySource::kSumo;
  OccupancySnapshot snap;
  SlotOccupant car;
  car.slot = 2;
  car.vehicle_type = "van";
  car.footprint.length_m = 5.1;
  car.footprint.width_m = 2.0;
  snap.occupants = {car};
  Rng rng(5);
  const std::vector<SlotOccupancy> o = draw_occupancy(spec, 4, {snap}, rng);
  EXPECT_EQ(occupied(o), 1);
  EXPECT_TRUE(o[2].occupied);
  EXPECT_EQ(o[2].vehicle_type, "van");
  EXPECT_DOUBLE_EQ(o[2].length_m, 5.1);
  EXPECT_DOUBLE_EQ(o[2].width_m, 2.0);
}

}  // namespace
}  // namespace parkrl
