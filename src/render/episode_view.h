// Episodes drawn over their scenario, to scale: the path of the body centre
// coloured by speed (or by gear), the car's outline every k steps, the start
// and final pose, the ray hits at chosen steps, and a caption. Also many
// episodes on one lot (the paper's Fig. 7 style) and the frames of an
// animation. Pure functions of their inputs; thread-safe.
#pragma once

#include <string>
#include <vector>

#include "render/birdseye.h"
#include "scenario/episode.h"

namespace parkrl {

namespace palette {
inline constexpr Image::Bgr kPathForward{255, 200, 0};
inline constexpr Image::Bgr kPathReverse{220, 60, 220};
inline constexpr Image::Bgr kFootprint{200, 200, 200};
inline constexpr Image::Bgr kFinalCar{0, 230, 255};
inline constexpr Image::Bgr kRayHit{40, 40, 255};
inline constexpr Image::Bgr kRay{150, 150, 255};
// Outcome colours (overlays, montage borders).
inline constexpr Image::Bgr kSuccess{80, 220, 80};
inline constexpr Image::Bgr kCollision{60, 60, 240};
inline constexpr Image::Bgr kTimeout{0, 200, 240};
inline constexpr Image::Bgr kOutOfBounds{200, 80, 200};
}  // namespace palette

Image::Bgr outcome_colour(EpisodeOutcome outcome);

enum class PathColour { kSpeed, kGear };

struct EpisodeStyle {
  BirdseyeStyle view;
  PathColour colour = PathColour::kSpeed;
  double speed_scale_m_s = 2.5;   // top of the speed colour bar
  int footprint_every = 10;       // 0: none
  std::vector<int> ray_steps;     // steps whose ray hits are drawn (negative: from the end)
};

// The part of the lot around an episode: its path, start and target slot
// with `margin_m` around them (at least 30 x 18 m), inside the lot's bounds.
Bounds2 episode_window(const Scenario& scenario, const Episode& episode, double margin_m);

// The path colour at `speed_m_s` on the speed scale (a turbo colour map).
Image::Bgr speed_colour(double speed_m_s, double speed_scale_m_s);

Image draw_episode(const Scenario& scenario, const Episode& episode, const EpisodeStyle& style,
                   const std::string& caption);

// Many episodes of one lot on one image, each path in its outcome's colour,
// with its final footprint.
Image draw_overlay(const Scenario& scenario, const std::vector<const Episode*>& episodes, const EpisodeStyle& style,
                   const std::string& caption);

// Frame `step` of an animation: the path so far, the car and its rays now.
Image draw_episode_frame(const Scenario& scenario, const Episode& episode, int step, const EpisodeStyle& style,
                         const std::string& caption);

}  // namespace parkrl
