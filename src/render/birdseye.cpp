#include "render/birdseye.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/text_file.h"

#include "cv_draw.h"
#include "cv_image.h"

namespace parkrl {

int PixelFrame::width_px() const {
  return static_cast<int>(std::ceil((bounds.max_m.x() - bounds.min_m.x()) * style.px_per_m)) + 2 * style.margin_px;
}
int PixelFrame::height_px() const {
  return static_cast<int>(std::ceil((bounds.max_m.y() - bounds.min_m.y()) * style.px_per_m)) + 2 * style.margin_px +
         style.caption_px;
}
Vec2 PixelFrame::to_px(const Vec2& p_m) const {
  return {style.margin_px + (p_m.x() - bounds.min_m.x()) * style.px_per_m,
          style.caption_px + style.margin_px + (bounds.max_m.y() - p_m.y()) * style.px_per_m};
}

PixelFrame pixel_frame(const Scenario& scenario, const BirdseyeStyle& style) {
  return {style.window_m.value_or(scenario.bounds), style};
}

namespace {

void draw_metre_bar(cv::Mat& img, const PixelFrame& f) {
  const double metres = 5.0;
  const int x0 = f.style.margin_px + 4;
  const int y0 = img.rows - f.style.margin_px / 2 - 2;
  const int x1 = x0 + static_cast<int>(std::lround(metres * f.style.px_per_m));
  cv::line(img, {x0, y0}, {x1, y0}, cv::Scalar(255, 255, 255), 2);
  cv::line(img, {x0, y0 - 4}, {x0, y0 + 1}, cv::Scalar(255, 255, 255), 2);
  cv::line(img, {x1, y0 - 4}, {x1, y0 + 1}, cv::Scalar(255, 255, 255), 2);
  cv::putText(img, "5 m", {x1 + 4, y0 + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

// Each vehicle's track as a thin line of its centre, then its car at time_s
// (or at its own track time, where `track_s` holds one per vehicle); a
// pedestrian's in yellow, and the pedestrian as a disc (a box of half a
// metre would not show its heading anyway).
void draw_traffic(cv::Mat& img, const PixelFrame& f, const ScenarioTraffic& traffic, double time_s,
                  const std::vector<double>& track_s) {
  for (const TrafficVehicle& v : traffic.vehicles) {
    std::vector<cv::Point> track;
    for (const Pose2& p : v.poses) track.push_back(fixed(f.to_px(p.position())));
    const Image::Bgr& c = v.pedestrian ? palette::kPedestrianTrack : palette::kTrafficTrack;
    cv::polylines(img, track, false, colour(c), 1, cv::LINE_8, kShift);
  }
  const bool own_times = track_s.size() == traffic.vehicles.size();
  for (size_t i = 0; i < traffic.vehicles.size(); ++i) {
    const TrafficVehicle& v = traffic.vehicles[i];
    const std::optional<OrientedBox> box = traffic_box_at(v, traffic.period_s, own_times ? track_s[i] : time_s);
    if (!box) continue;
    if (v.pedestrian) {
      const int radius_px = std::max(2, static_cast<int>(std::lround(0.5 * box->width_m * f.style.px_per_m)));
      cv::circle(img, fixed(f.to_px(box->centre_m)), radius_px << kShift, colour(palette::kPedestrian), cv::FILLED,
                 cv::LINE_AA, kShift);
    } else {
      draw_car(img, f, *box, palette::kTrafficCar);
    }
  }
}

}  // namespace

Image draw_scenario(const Scenario& sc, const BirdseyeStyle& style, const std::string& caption) {
  const PixelFrame f = pixel_frame(sc, style);
  cv::Mat img(f.height_px(), f.width_px(), CV_8UC3, colour(palette::kGround));
  // Lanes as their corridors.
  for (const ScenarioLane& lane : sc.lanes) {
    for (const OrientedBox& strip : polyline_strips(lane.shape_m, lane.width_m)) fill_box(img, f, strip, palette::kLane);
  }
  fill_box(img, f, sc.target.box, palette::kTarget);
  for (const ScenarioSlot& s : sc.slots) outline_box(img, f, s.box, palette::kSlotLine, 1);
  for (const StaticBox& s : sc.statics) {
    switch (s.kind) {
      case StaticKind::kParkedCar: draw_car(img, f, s.box, palette::kParkedCar); break;
      case StaticKind::kPillar: fill_box(img, f, s.box, palette::kPillar); break;
      case StaticKind::kWall:
      case StaticKind::kCurb: fill_box(img, f, s.box, palette::kWall); break;
    }
  }
  draw_traffic(img, f, sc.traffic, style.traffic_time_s, style.traffic_track_s);
  const Vec2 m = f.to_px(sc.milestone_m);
  cv::circle(img, fixed(m), static_cast<int>(std::lround(sc.milestone_radius_m * style.px_per_m * 16)),
             colour(palette::kMilestone), 2, cv::LINE_AA, kShift);
  // Goal heading arrows inside the target.
  for (double h : sc.target.goal_headings_rad) {
    const Vec2 c = sc.target.box.centre_m;
    cv::arrowedLine(img, fixed(f.to_px(c - 1.0 * heading_dir(h))), fixed(f.to_px(c + 1.0 * heading_dir(h))),
                    cv::Scalar(255, 255, 255), 1, cv::LINE_AA, kShift, 0.3);
  }
  draw_car(img, f, {sc.start.position(), sc.start.heading_rad, sc.vehicle.length_m, sc.vehicle.width_m}, palette::kStart);
  draw_metre_bar(img, f);
  caption_band(img, style, caption);
  return from_mat(img);
}

void write_png(const Image& image, const std::string& path) {
  const cv::Mat mat = to_mat(image);
  write_file_atomic(
      path,
      [&](const std::string& tmp) {
        if (!cv::imwrite(tmp, mat)) throw std::runtime_error("cannot write image " + path);
      },
      ".png");  // OpenCV picks the format by the extension
}

}  // namespace parkrl
