// numpy arrays from parkrl's plain values, shared by the bound classes.
#pragma once

#include <pybind11/numpy.h>

#include <algorithm>
#include <vector>

#include "render/image.h"

namespace parkrl::python {

// An 8-bit BGR image as an H x W x 3 RGB array (Gymnasium's rgb_array).
inline pybind11::array_t<uint8_t> rgb_array(const Image& image) {
  pybind11::array_t<uint8_t> out({image.height_px, image.width_px, 3});
  uint8_t* o = out.mutable_data();
  const size_t pixels = static_cast<size_t>(image.width_px) * image.height_px;
  for (size_t p = 0; p < pixels; ++p) {
    o[3 * p] = image.bgr[3 * p + 2];
    o[3 * p + 1] = image.bgr[3 * p + 1];
    o[3 * p + 2] = image.bgr[3 * p];
  }
  return out;
}

inline pybind11::array_t<float> float_array(const std::vector<float>& v) {
  pybind11::array_t<float> out(static_cast<pybind11::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

}  // namespace parkrl::python
