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

TEST(Birdseye, TrafficIsDrawnWhereItIsAtTheStylesTime) {
  Scenario sc = ScenarioGenerator(load_scenario_spec(test::source_path("scenarios/rarlap.yaml"))).generate(0);
  // A vehicle crossing the lot along y = 10 from x = -10 to 10 between 1 s and 3 s.
  TrafficVehicle v;
  v.id = "passing";
  v.length_m = 4.5;
  v.width_m = 1.8;
  v.start_s = 1.0;
  for (int k = 0; k <= 20; ++k) v.poses.push_back({-10.0 + k, 10.0, 0.0});
  sc.traffic.period_s = 0.1;
  sc.traffic.vehicles = {v};
  BirdseyeStyle style;
  const PixelFrame f = pixel_frame(sc, style);
  auto colour_at = [&](const Image& img, const Vec2& p_m) {
    const Vec2 px = f.to_px(p_m);
    return img.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  };
  // Its body, off the nose wedge and the track's line: at 2 s it is at x = 0.
  const Vec2 body_at_2s(-1.2, 10.5);
  style.traffic_time_s = 2.0;
  EXPECT_EQ(colour_at(draw_scenario(sc, style, ""), body_at_2s), palette::kTrafficCar);
  // Before it enters only its track is drawn.
  style.traffic_time_s = 0.0;
  const Image before = draw_scenario(sc, style, "");
  EXPECT_NE(colour_at(before, body_at_2s), palette::kTrafficCar);
  // The 1 px track line lies within a pixel of its centre line.
  bool track = false;
  for (double dy : {-0.07, 0.0, 0.07}) track = track || colour_at(before, Vec2(0.0, 10.0 + dy)) == palette::kTrafficTrack;
  EXPECT_TRUE(track);
}

}  // namespace
}  // namespace parkrl
