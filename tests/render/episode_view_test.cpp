// Episode drawings: pixels at known world points have the expected colours;
// animations and learning curves are real files that read back.
#include "render/episode_view.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "render/plot.h"
#include "render/video.h"
#include "scenario/generator.h"
#include "scenario/spec_yaml.h"
#include "test_paths.h"

namespace parkrl {
namespace {

// The paper's scene and a hand-made episode along the aisle towards -x:
// 4 m forward at 2 m/s, then 4 m at -1 m/s in reverse gear (the pose moves
// on for simplicity; the renderer only looks at gear and speed).
struct Fixture {
  Scenario sc = ScenarioGenerator(load_scenario_spec(test::source_path("scenarios/rarlap.yaml"))).generate(0);
  Episode ep;
  Fixture() {
    ep.outcome = EpisodeOutcome::kTimeout;
    const double y = 3.16;
    for (int i = 0; i <= 8; ++i) {
      EpisodeStep s;
      s.time_s = 0.1 * i;
      s.pose = {16.0 - 1.0 * i, y, std::numbers::pi};
      s.gear = i <= 4 ? 1 : -1;
      s.speed_m_s = i <= 4 ? 2.0 : -1.0;
      ep.steps.push_back(s);
    }
  }
};

Image::Bgr pixel(const Image& img, const Scenario& sc, const EpisodeStyle& st, const Vec2& p_m) {
  const Vec2 px = pixel_frame(sc, st.view).to_px(p_m);
  return img.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
}

TEST(EpisodeView, PathAndTargetPixelsByGear) {
  const Fixture fx;
  EpisodeStyle st;
  st.colour = PathColour::kGear;
  st.footprint_every = 0;
  st.ray_steps.clear();
  const Image img = draw_episode(fx.sc, fx.ep, st, "test");
  EXPECT_EQ(pixel(img, fx.sc, st, fx.sc.target.box.centre_m + Vec2(1.2, 1.5)), palette::kTarget);
  // On the path between steps 1 and 2 (forward), and 6 and 7 (reverse).
  EXPECT_EQ(pixel(img, fx.sc, st, {14.5, 3.16}), palette::kPathForward);
  EXPECT_EQ(pixel(img, fx.sc, st, {9.5, 3.16}), palette::kPathReverse);
}

TEST(EpisodeView, PathPixelsBySpeed) {
  const Fixture fx;
  EpisodeStyle st;
  st.footprint_every = 0;
  st.ray_steps.clear();
  const Image img = draw_episode(fx.sc, fx.ep, st, "test");
  EXPECT_EQ(pixel(img, fx.sc, st, {14.5, 3.16}), speed_colour(2.0, st.speed_scale_m_s));
  EXPECT_EQ(pixel(img, fx.sc, st, {9.5, 3.16}), speed_colour(1.0, st.speed_scale_m_s));
  EXPECT_NE(speed_colour(2.0, 2.5), speed_colour(1.0, 2.5));
}

TEST(EpisodeView, RayHitsAndOverlayOutcomeColour) {
  Fixture fx;
  // One ray to the car's left (-y here: the car faces -x) that hits at 3 m.
  fx.ep.rays.rays = {{0.0, 0.0, std::numbers::pi / 2}};
  fx.ep.rays.max_range_m = 8.0;
  for (EpisodeStep& s : fx.ep.steps) s.ranges_m = {3.0};
  EpisodeStyle st;
  st.footprint_every = 0;
  st.ray_steps = {0};
  const Image img = draw_episode(fx.sc, fx.ep, st, "");
  EXPECT_EQ(pixel(img, fx.sc, st, {16.0, 3.16 - 3.0}), palette::kRayHit);
  fx.ep.outcome = EpisodeOutcome::kCollision;
  const Image ov = draw_overlay(fx.sc, {&fx.ep}, st, "");
  EXPECT_EQ(pixel(ov, fx.sc, st, {9.5, 3.16}), palette::kCollision);
}

TEST(EpisodeView, VideoHasOneFramePerStep) {
  const Fixture fx;
  const std::string path = (test::temp_dir("episode_video") / "episode.mp4").string();
  EXPECT_EQ(write_episode_video(fx.sc, fx.ep, EpisodeStyle{}, "video", path, 10.0), 9);
  const VideoInfo info = probe_video(path);
  EXPECT_EQ(info.frames, 9);
  EXPECT_GT(info.width_px, 100);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp.mp4"));
  std::filesystem::remove(path);
}

TEST(Plot, SeriesAreDrawnInTheirColours) {
  PlotPanel p{"test", {{"a", {0, 1, 2}, {0, 1, 0}}, {"b", {0, 1, 2}, {1, 1, 1}}}};
  PlotStyle st;
  st.columns = 1;
  const Image img = plot_panels({p}, st);
  EXPECT_EQ(img.width_px, st.panel_width_px);
  int a = 0, b = 0;
  for (int y = 0; y < img.height_px; ++y)
    for (int x = 0; x < img.width_px; ++x) {
      a += img.at(x, y) == series_colour(0);
      b += img.at(x, y) == series_colour(1);
    }
  EXPECT_GT(a, 100);
  EXPECT_GT(b, 100);
}

}  // namespace
}  // namespace parkrl
