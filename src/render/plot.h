// Line plots (learning curves) drawn with OpenCV. Debian 12 does package C++
// plotting libraries (libplplot-dev, libmgl-dev); parkrl draws its few
// curves with OpenCV, which the bird's-eye images already link, rather than
// add a second drawing stack. It knows panels, series, ticks and a legend.
#pragma once

#include <string>
#include <vector>

#include "render/image.h"

namespace parkrl {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;  // non-finite values break the line
};

struct PlotPanel {
  std::string title;
  std::vector<Series> series;  // series i of every panel shares colour i
  bool fixed_range = false;    // use [y_min, y_max] instead of the data's range
  double y_min = 0.0;
  double y_max = 1.0;
};

// Colour of series i (tab10-like, BGR).
Image::Bgr series_colour(int i);

struct PlotStyle {
  int panel_width_px = 480;
  int panel_height_px = 300;
  int columns = 2;
  std::string x_label = "env steps";
};

Image plot_panels(const std::vector<PlotPanel>& panels, const PlotStyle& style);

}  // namespace parkrl
