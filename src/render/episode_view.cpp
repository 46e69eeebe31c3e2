#include "render/episode_view.h"

#include "render/cv_draw.h"
#include "render/cv_image.h"

namespace parkrl {

Image draw_episode(const Scenario& scenario, const Episode& episode, const BirdseyeStyle& style,
                   const std::string& caption, int footprint_every) {
  cv::Mat img = to_mat(draw_scenario(scenario, style, caption));
  const PixelFrame f = pixel_frame(scenario, style);
  const auto& steps = episode.steps;
  auto footprint = [&](const Pose2& p) {
    return OrientedBox{{p.x_m, p.y_m}, p.heading_rad, scenario.vehicle.length_m, scenario.vehicle.width_m};
  };
  for (size_t i = 0; footprint_every > 0 && i + 1 < steps.size(); i += footprint_every) {
    outline_box(img, f, footprint(steps[i].pose), palette::kFootprint, 1);
  }
  for (size_t i = 1; i < steps.size(); ++i) {
    const Vec2 a(steps[i - 1].pose.x_m, steps[i - 1].pose.y_m);
    const Vec2 b(steps[i].pose.x_m, steps[i].pose.y_m);
    const Image::Bgr& c = steps[i].gear >= 0 ? palette::kPathForward : palette::kPathReverse;
    cv::line(img, fixed(f.to_px(a)), fixed(f.to_px(b)), colour(c), 2, cv::LINE_AA, kShift);
  }
  if (!steps.empty()) outline_box(img, f, footprint(steps.back().pose), palette::kFinalCar, 2);
  return from_mat(img);
}

}  // namespace parkrl
