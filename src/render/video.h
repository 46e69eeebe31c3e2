// An episode as a video (MP4, MPEG-4 Part 2 through OpenCV's FFmpeg writer:
// Debian's OpenCV 4.6 has no GIF writer). One frame per decision step.
#pragma once

#include <string>

#include "render/episode_view.h"

namespace parkrl {

// Writes `path` (".mp4") whole or not at all; std::runtime_error if the
// writer cannot be opened. Returns the number of frames written.
int write_episode_video(const Scenario& scenario, const Episode& episode, const EpisodeStyle& style,
                        const std::string& caption, const std::string& path, double fps);

// Frames in a video file and its frame size, read back through OpenCV (for
// tests and checks); frames = -1 when it cannot be opened.
struct VideoInfo {
  int frames = -1;
  int width_px = 0;
  int height_px = 0;
};
VideoInfo probe_video(const std::string& path);

}  // namespace parkrl
