// Drawing helpers shared by the bird's-eye views. Include only from .cpp
// files of src/render (it pulls in OpenCV).
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "render/birdseye.h"

namespace parkrl {

inline cv::Scalar colour(const Image::Bgr& c) { return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)}; }

// Sub-pixel drawing: OpenCV takes fixed-point coordinates with this many
// fraction bits.
constexpr int kShift = 4;
inline cv::Point fixed(const Vec2& px) { return {static_cast<int>(std::lround(px.x() * 16)), static_cast<int>(std::lround(px.y() * 16))}; }

inline std::vector<cv::Point> box_points(const PixelFrame& f, const OrientedBox& b) {
  std::vector<cv::Point> pts;
  for (const Vec2& c : b.corners()) pts.push_back(fixed(f.to_px(c)));
  return pts;
}

inline void fill_box(cv::Mat& img, const PixelFrame& f, const OrientedBox& b, const Image::Bgr& c) {
  const std::vector<cv::Point> pts = box_points(f, b);
  cv::fillConvexPoly(img, pts, colour(c), cv::LINE_AA, kShift);
}

inline void outline_box(cv::Mat& img, const PixelFrame& f, const OrientedBox& b, const Image::Bgr& c, int thickness) {
  const std::vector<std::vector<cv::Point>> pts{box_points(f, b)};
  cv::polylines(img, pts, true, colour(c), thickness, cv::LINE_AA, kShift);
}

// A car footprint with a wedge at its front, so headings can be read.
inline void draw_car(cv::Mat& img, const PixelFrame& f, const OrientedBox& b, const Image::Bgr& c) {
  fill_box(img, f, b, c);
  const Vec2 h = heading_dir(b.heading_rad);
  const Vec2 l(-h.y(), h.x());
  const Vec2 nose = b.centre_m + 0.5 * b.length_m * h;
  const std::vector<cv::Point> wedge{fixed(f.to_px(nose)), fixed(f.to_px(nose - 0.3 * b.length_m * h + 0.3 * b.width_m * l)),
                                     fixed(f.to_px(nose - 0.3 * b.length_m * h - 0.3 * b.width_m * l))};
  cv::fillConvexPoly(img, wedge, cv::Scalar(240, 240, 240), cv::LINE_AA, kShift);
}

// The caption band at the top, drawn last so that nothing of a windowed
// view (which reaches past the window) covers it.
inline void caption_band(cv::Mat& img, const BirdseyeStyle& style, const std::string& caption) {
  if (style.caption_px <= 0) return;
  cv::rectangle(img, cv::Rect(0, 0, img.cols, style.caption_px), colour(palette::kGround), cv::FILLED);
  if (!caption.empty()) {
    cv::putText(img, caption, {style.margin_px, style.caption_px - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

}  // namespace parkrl
