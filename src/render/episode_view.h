// One episode drawn over its scenario: the path of the body centre coloured
// by gear, the car's outline every `footprint_every` steps and at the end.
// Pure function of its inputs; thread-safe.
#pragma once

#include <string>

#include "render/birdseye.h"
#include "scenario/episode.h"

namespace parkrl {

namespace palette {
inline constexpr Image::Bgr kPathForward{255, 200, 0};
inline constexpr Image::Bgr kPathReverse{220, 60, 220};
inline constexpr Image::Bgr kFootprint{200, 200, 200};
inline constexpr Image::Bgr kFinalCar{0, 230, 255};
}  // namespace palette

Image draw_episode(const Scenario& scenario, const Episode& episode, const BirdseyeStyle& style,
                   const std::string& caption, int footprint_every = 10);

}  // namespace parkrl
