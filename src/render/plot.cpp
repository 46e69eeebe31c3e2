#include "render/plot.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cv_image.h"

namespace parkrl {

Image::Bgr series_colour(int i) {
  static constexpr Image::Bgr kColours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}, {189, 103, 148},
                                            {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};
  return kColours[static_cast<size_t>(i) % std::size(kColours)];
}

namespace {

cv::Scalar bgr(const Image::Bgr& c) { return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)}; }

// "Nice" tick spacing: 1, 2 or 5 times a power of ten, about `n` ticks.
double tick_step(double span, int n) {
  const double raw = span / std::max(n, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10.0 * p;
}

std::string tick_label(double v) {
  char b[32];
  const double a = std::abs(v);
  if (a >= 1e6) {
    std::snprintf(b, sizeof(b), "%gM", v / 1e6);
  } else if (a >= 1e4) {
    std::snprintf(b, sizeof(b), "%gk", v / 1e3);
  } else {
    std::snprintf(b, sizeof(b), "%g", v);
  }
  return b;
}

void draw_panel(cv::Mat& img, const cv::Rect& area, const PlotPanel& p, const PlotStyle& st) {
  cv::rectangle(img, area, cv::Scalar(255, 255, 255), cv::FILLED);
  const int left = 56, right = 12, top = 26, bottom = 40;
  const cv::Rect plot(area.x + left, area.y + top, area.width - left - right, area.height - top - bottom);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : p.series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (p.fixed_range) y0 = p.y_min, y1 = p.y_max;
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y0 -= 0.5, y1 += 0.5;
  const double pad = 0.04 * (y1 - y0);
  if (!p.fixed_range) y0 -= pad, y1 += pad;
  auto px = [&](double x, double y) {
    return cv::Point2d(plot.x + (x - x0) / (x1 - x0) * plot.width, plot.y + plot.height - (y - y0) / (y1 - y0) * plot.height);
  };
  const cv::Scalar grid(225, 225, 225), ink(40, 40, 40);
  for (double step = tick_step(y1 - y0, 5), v = std::ceil(y0 / step) * step; v <= y1 + 1e-12; v += step) {
    const int y = static_cast<int>(std::lround(px(x0, v).y));
    cv::line(img, {plot.x, y}, {plot.x + plot.width, y}, grid, 1);
    cv::putText(img, tick_label(std::abs(v) < 1e-12 ? 0.0 : v), {area.x + 4, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1,
                cv::LINE_AA);
  }
  for (double step = tick_step(x1 - x0, 5), v = std::ceil(x0 / step) * step; v <= x1 + 1e-12; v += step) {
    const int x = static_cast<int>(std::lround(px(v, y0).x));
    cv::line(img, {x, plot.y}, {x, plot.y + plot.height}, grid, 1);
    cv::putText(img, tick_label(v), {x - 12, plot.y + plot.height + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1, cv::LINE_AA);
  }
  cv::rectangle(img, plot, ink, 1);
  cv::putText(img, p.title, {area.x + left, area.y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1, cv::LINE_AA);
  cv::putText(img, st.x_label, {plot.x + plot.width / 2 - 30, area.y + area.height - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink,
              1, cv::LINE_AA);
  // Lines clipped to the plot; a legend at the top right on a light box.
  cv::Mat roi = img(plot);
  for (size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    for (size_t i = 1; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
      const cv::Point2d a = px(s.x[i - 1], s.y[i - 1]) - cv::Point2d(plot.x, plot.y);
      const cv::Point2d b = px(s.x[i], s.y[i]) - cv::Point2d(plot.x, plot.y);
      cv::line(roi, cv::Point(std::lround(a.x * 16), std::lround(a.y * 16)), cv::Point(std::lround(b.x * 16), std::lround(b.y * 16)),
               bgr(series_colour(static_cast<int>(k))), 2, cv::LINE_AA, 4);
    }
  }
  const int lx = area.x + area.width - 150;
  if (!p.series.empty()) {
    const cv::Rect box(lx - 4, area.y + 4, 146, 14 * static_cast<int>(p.series.size()) + 4);
    cv::Mat under = img(box & cv::Rect(0, 0, img.cols, img.rows));
    cv::addWeighted(under, 0.25, cv::Mat(under.size(), under.type(), cv::Scalar(255, 255, 255)), 0.75, 0.0, under);
  }
  for (size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    const int ly = area.y + 14 + 14 * static_cast<int>(k);
    cv::line(img, {lx, ly - 4}, {lx + 16, ly - 4}, bgr(series_colour(static_cast<int>(k))), 2);
    cv::putText(img, s.label.substr(0, 22), {lx + 20, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.35, ink, 1, cv::LINE_AA);
  }
}

}  // namespace

Image plot_panels(const std::vector<PlotPanel>& panels, const PlotStyle& st) {
  const int cols = std::max(1, std::min<int>(st.columns, static_cast<int>(panels.size())));
  const int rows = std::max<int>(1, (static_cast<int>(panels.size()) + cols - 1) / cols);
  cv::Mat img(rows * st.panel_height_px, cols * st.panel_width_px, CV_8UC3, cv::Scalar(245, 245, 245));
  for (size_t i = 0; i < panels.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    draw_panel(img, cv::Rect(c * st.panel_width_px + 2, r * st.panel_height_px + 2, st.panel_width_px - 4, st.panel_height_px - 4),
               panels[i], st);
  }
  return from_mat(img);
}

}  // namespace parkrl
