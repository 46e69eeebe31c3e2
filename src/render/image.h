// An 8-bit BGR image as plain bytes, so that headers outside src/render need
// no OpenCV (docs/architecture.md: heavy headers stay in the .cpp
// files).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace parkrl {

struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> bgr;  // row-major, 3 bytes a pixel

  struct Bgr {
    uint8_t b, g, r;
    bool operator==(const Bgr&) const = default;
  };
  Bgr at(int x_px, int y_px) const {
    const size_t i = 3 * (static_cast<size_t>(y_px) * width_px + x_px);
    return {bgr[i], bgr[i + 1], bgr[i + 2]};
  }
};

// Writes a PNG; the file appears whole or not at all (temp + rename).
void write_png(const Image& image, const std::string& path);

}  // namespace parkrl
