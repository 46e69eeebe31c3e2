// Conversions between parkrl::Image and cv::Mat. Include only from .cpp
// files of src/render (it pulls in OpenCV).
#pragma once

#include <opencv2/core.hpp>

#include <cstring>

#include "render/image.h"

namespace parkrl {

inline Image from_mat(const cv::Mat& mat) {
  Image image{mat.cols, mat.rows, std::vector<uint8_t>(static_cast<size_t>(mat.cols) * mat.rows * 3)};
  for (int y = 0; y < mat.rows; ++y) std::memcpy(&image.bgr[static_cast<size_t>(y) * mat.cols * 3], mat.ptr(y), mat.cols * 3);
  return image;
}

inline cv::Mat to_mat(const Image& image) {
  cv::Mat mat(image.height_px, image.width_px, CV_8UC3);
  for (int y = 0; y < mat.rows; ++y) std::memcpy(mat.ptr(y), &image.bgr[static_cast<size_t>(y) * mat.cols * 3], mat.cols * 3);
  return mat;
}

}  // namespace parkrl
