#include "render/montage.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "cv_image.h"

namespace parkrl {

Image montage(const std::vector<MontageCell>& cells, int columns, int cell_width_px) {
  columns = std::max(1, std::min(columns, static_cast<int>(cells.size())));
  // Every cell takes the aspect of the first image.
  const Image& first = *cells.front().image;
  const int cell_h = std::max(1, static_cast<int>(std::lround(static_cast<double>(first.height_px) * cell_width_px / first.width_px)));
  const int gap = 4;
  const int rows = (static_cast<int>(cells.size()) + columns - 1) / columns;
  cv::Mat out(rows * (cell_h + gap) + gap, columns * (cell_width_px + gap) + gap, CV_8UC3, cv::Scalar(25, 25, 25));
  for (size_t i = 0; i < cells.size(); ++i) {
    const int col = static_cast<int>(i) % columns;
    const int row = static_cast<int>(i) / columns;
    cv::Mat scaled;
    cv::resize(to_mat(*cells[i].image), scaled, {cell_width_px, cell_h}, 0, 0, cv::INTER_AREA);
    const cv::Rect where(gap + col * (cell_width_px + gap), gap + row * (cell_h + gap), cell_width_px, cell_h);
    scaled.copyTo(out(where));
    if (cells[i].border) {
      const Image::Bgr c = *cells[i].border;
      cv::rectangle(out, where, cv::Scalar(c.b, c.g, c.r), 3);
    }
  }
  return from_mat(out);
}

}  // namespace parkrl
