#include "render/episode_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cv_draw.h"
#include "cv_image.h"

namespace parkrl {

Image::Bgr outcome_colour(EpisodeOutcome o) {
  switch (o) {
    case EpisodeOutcome::kSuccess: return palette::kSuccess;
    case EpisodeOutcome::kCollision: return palette::kCollision;
    case EpisodeOutcome::kOutOfBounds: return palette::kOutOfBounds;
    case EpisodeOutcome::kTimeout:
    case EpisodeOutcome::kRunning: return palette::kTimeout;
  }
  return palette::kTimeout;
}

Image::Bgr speed_colour(double speed_m_s, double scale_m_s) {
  // OpenCV's turbo map (applyColorMap on one grey level) is the lookup.
  static const cv::Mat lut = [] {
    cv::Mat grey(1, 256, CV_8UC1), out;
    for (int i = 0; i < 256; ++i) grey.at<uint8_t>(0, i) = static_cast<uint8_t>(i);
    cv::applyColorMap(grey, out, cv::COLORMAP_TURBO);
    return out;
  }();
  const double u = scale_m_s > 0.0 ? std::clamp(std::abs(speed_m_s) / scale_m_s, 0.0, 1.0) : 0.0;
  const cv::Vec3b c = lut.at<cv::Vec3b>(0, static_cast<int>(std::lround(u * 255.0)));
  return {c[0], c[1], c[2]};
}

Bounds2 episode_window(const Scenario& sc, const Episode& e, double margin_m) {
  Vec2 lo = sc.target.box.centre_m, hi = lo;
  auto add = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const Vec2& c : sc.target.box.corners()) add(c);
  add(sc.start.position());
  for (const EpisodeStep& s : e.steps) add(s.pose.position());
  // At least 30 x 18 m, so that the caption and the scale bars fit.
  const Vec2 centre = 0.5 * (lo + hi);
  const Vec2 half = (0.5 * (hi - lo) + Vec2(margin_m, margin_m)).cwiseMax(Vec2(15.0, 9.0));
  return {(centre - half).cwiseMax(sc.bounds.min_m), (centre + half).cwiseMin(sc.bounds.max_m)};
}

namespace {

OrientedBox footprint(const Scenario& sc, const Pose2& p) {
  return {{p.x_m, p.y_m}, p.heading_rad, sc.vehicle.length_m, sc.vehicle.width_m};
}

void draw_path(cv::Mat& img, const PixelFrame& f, const Episode& e, size_t last, const EpisodeStyle& st,
               const Image::Bgr* fixed_colour) {
  const auto& steps = e.steps;
  for (size_t i = 1; i <= last && i < steps.size(); ++i) {
    Image::Bgr c;
    if (fixed_colour != nullptr) {
      c = *fixed_colour;
    } else if (st.colour == PathColour::kGear) {
      c = steps[i].gear >= 0 ? palette::kPathForward : palette::kPathReverse;
    } else {
      c = speed_colour(steps[i].speed_m_s, st.speed_scale_m_s);
    }
    cv::line(img, fixed(f.to_px(steps[i - 1].pose.position())), fixed(f.to_px(steps[i].pose.position())), colour(c), 2,
             cv::LINE_AA, kShift);
    // Gear changes as white rings: where the car stopped and reversed.
    if (fixed_colour == nullptr && steps[i].gear != steps[i - 1].gear) {
      cv::circle(img, fixed(f.to_px(steps[i].pose.position())), 4 * 16, cv::Scalar(255, 255, 255), 1, cv::LINE_AA, kShift);
    }
  }
}

// The rays of one step from their origins to their readings; a dot where a ray hit.
void draw_rays(cv::Mat& img, const PixelFrame& f, const Episode& e, size_t step) {
  const EpisodeStep& s = e.steps[step];
  if (s.ranges_m.size() != e.rays.rays.size()) return;  // an episode recorded without ranges
  const Vec2 h = heading_dir(s.pose.heading_rad), l(-h.y(), h.x());
  for (size_t k = 0; k < s.ranges_m.size(); ++k) {
    const RaySpec& r = e.rays.rays[k];
    const Vec2 origin = s.pose.position() + r.x_m * h + r.y_m * l;
    const Vec2 dir = heading_dir(s.pose.heading_rad + r.angle_rad);
    const Vec2 end = origin + s.ranges_m[k] * dir;
    cv::line(img, fixed(f.to_px(origin)), fixed(f.to_px(end)), colour(palette::kRay), 1, cv::LINE_AA, kShift);
    if (s.ranges_m[k] < e.rays.max_range_m) {
      cv::circle(img, fixed(f.to_px(end)), 3 * 16, colour(palette::kRayHit), cv::FILLED, cv::LINE_AA, kShift);
    }
  }
}

// A colour bar for the speed scale, bottom right.
void draw_speed_bar(cv::Mat& img, const EpisodeStyle& st) {
  const int w = 100, h = 8, x0 = img.cols - w - st.view.margin_px - 75, y0 = img.rows - st.view.margin_px / 2 - 8;
  if (x0 < 0 || y0 < 0) return;
  for (int i = 0; i < w; ++i) {
    const Image::Bgr c = speed_colour(st.speed_scale_m_s * i / (w - 1), st.speed_scale_m_s);
    cv::line(img, {x0 + i, y0}, {x0 + i, y0 + h}, colour(c), 1);
  }
  char label[32];
  std::snprintf(label, sizeof(label), "0-%.1f m/s", st.speed_scale_m_s);
  cv::putText(img, label, {x0 + w + 4, y0 + h}, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

size_t resolve_step(int s, size_t n) {
  const long long i = s < 0 ? static_cast<long long>(n) + s : s;
  return static_cast<size_t>(std::clamp<long long>(i, 0, static_cast<long long>(n) - 1));
}

// The style with the traffic drawn where it was at `step` of the episode.
BirdseyeStyle view_at(const EpisodeStyle& st, const Episode& e, size_t step) {
  BirdseyeStyle view = st.view;
  if (step < e.steps.size()) {
    view.traffic_time_s = e.steps[step].time_s;
    view.traffic_track_s = e.steps[step].traffic_track_s;
  }
  return view;
}

}  // namespace

Image draw_episode(const Scenario& sc, const Episode& e, const EpisodeStyle& st, const std::string& caption) {
  cv::Mat img = to_mat(draw_scenario(sc, view_at(st, e, e.steps.size() - 1), caption));
  const PixelFrame f = pixel_frame(sc, st.view);
  const auto& steps = e.steps;
  for (size_t i = 0; st.footprint_every > 0 && i + 1 < steps.size(); i += st.footprint_every) {
    outline_box(img, f, footprint(sc, steps[i].pose), palette::kFootprint, 1);
  }
  if (steps.empty()) return from_mat(img);
  for (int s : st.ray_steps) draw_rays(img, f, e, resolve_step(s, steps.size()));
  draw_path(img, f, e, steps.size() - 1, st, nullptr);
  outline_box(img, f, footprint(sc, steps.back().pose), palette::kFinalCar, 2);
  if (st.colour == PathColour::kSpeed) draw_speed_bar(img, st);
  caption_band(img, st.view, caption);
  return from_mat(img);
}

Image draw_overlay(const Scenario& sc, const std::vector<const Episode*>& eps, const EpisodeStyle& st,
                   const std::string& caption) {
  cv::Mat img = to_mat(draw_scenario(sc, st.view, caption));
  const PixelFrame f = pixel_frame(sc, st.view);
  for (const Episode* e : eps) {
    if (e->steps.empty()) continue;
    const Image::Bgr c = outcome_colour(e->outcome);
    draw_path(img, f, *e, e->steps.size() - 1, st, &c);
    outline_box(img, f, footprint(sc, e->steps.back().pose), c, 1);
  }
  caption_band(img, st.view, caption);
  return from_mat(img);
}

Image draw_episode_frame(const Scenario& sc, const Episode& e, int step, const EpisodeStyle& st,
                         const std::string& caption) {
  const size_t now = e.steps.empty() ? 0 : resolve_step(step, e.steps.size());
  cv::Mat img = to_mat(draw_scenario(sc, view_at(st, e, now), caption));
  if (e.steps.empty()) return from_mat(img);
  const PixelFrame f = pixel_frame(sc, st.view);
  draw_path(img, f, e, now, st, nullptr);
  draw_rays(img, f, e, now);
  draw_car(img, f, footprint(sc, e.steps[now].pose), palette::kFinalCar);
  if (st.colour == PathColour::kSpeed) draw_speed_bar(img, st);
  char clock[48];
  std::snprintf(clock, sizeof(clock), "   t = %.1f s  v = %+.2f m/s", e.steps[now].time_s, e.steps[now].speed_m_s);
  caption_band(img, st.view, caption + clock);
  return from_mat(img);
}

}  // namespace parkrl
