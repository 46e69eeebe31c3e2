#include "render/birdseye.h"

#include <gtest/gtest.h>

#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

TEST(Birdseye, KnownWorldPointsHaveTheirColours) {
  const ScenarioGenerator gen(load_scenario_spec(test::source_path("scenarios/rarlap.yaml")));
  const Scenario sc = gen.generate(0);
  const BirdseyeStyle style;
  const Image img = draw_scenario(sc, style, "test");
  const PixelFrame f = pixel_frame(sc, style);
  EXPECT_EQ(img.width_px, f.width_px());
  auto at = [&](const Vec2& p_m) {
    const Vec2 px = f.to_px(p_m);
    return img.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  };
  // Inside the target slot, off its centre arrow.
  EXPECT_EQ(at(sc.target.box.centre_m + Vec2(1.2, 1.5)), palette::kTarget);
  // Behind the start car's nose wedge: the car body.
  EXPECT_EQ(at(sc.start.position() + Vec2(1.2, 0.0)), palette::kStart);
  // A parked car's side.
  EXPECT_EQ(at(Vec2(-5.34 + 0.6, -6.51 - 1.5)), palette::kParkedCar);
  // The middle of the bottom wall.
  EXPECT_EQ(at(Vec2(5.16, -15.04)), palette::kWall);
}

}  // namespace
}  // namespace parkrl
