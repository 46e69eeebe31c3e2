#include "render/video.h"

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <stdexcept>

#include "core/text_file.h"

#include "cv_draw.h"
#include "cv_image.h"

namespace parkrl {

int write_episode_video(const Scenario& sc, const Episode& e, const EpisodeStyle& st, const std::string& caption,
                        const std::string& path, double fps) {
  if (e.steps.empty()) throw std::runtime_error("cannot write a video of an episode without steps: " + path);
  const cv::Mat first = to_mat(draw_episode_frame(sc, e, 0, st, caption));
  // MPEG-4 wants even frame sizes: pad by one pixel where needed.
  const cv::Size size(first.cols + first.cols % 2, first.rows + first.rows % 2);
  int frames = 0;
  write_file_atomic(
      path,
      [&](const std::string& tmp) {
        cv::VideoWriter writer(tmp, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size);
        if (!writer.isOpened()) throw std::runtime_error("cannot open a video writer for " + path);
        for (size_t i = 0; i < e.steps.size(); ++i) {
          const cv::Mat frame = i == 0 ? first : to_mat(draw_episode_frame(sc, e, static_cast<int>(i), st, caption));
          cv::Mat padded;
          cv::copyMakeBorder(frame, padded, 0, size.height - frame.rows, 0, size.width - frame.cols,
                             cv::BORDER_REPLICATE);
          writer.write(padded);
          ++frames;
        }
        writer.release();
      },
      ".mp4");  // OpenCV picks the container by the extension
  return frames;
}

VideoInfo probe_video(const std::string& path) {
  VideoInfo info;
  cv::VideoCapture cap(path);
  if (!cap.isOpened()) return info;
  info.frames = 0;
  cv::Mat frame;
  while (cap.read(frame)) {
    ++info.frames;
    info.width_px = frame.cols;
    info.height_px = frame.rows;
  }
  return info;
}

}  // namespace parkrl
