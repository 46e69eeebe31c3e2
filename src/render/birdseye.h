// Bird's-eye drawing of a Scenario, to scale, with a metre bar: lanes, slot
// lines, parked cars and obstacles, moving traffic (tracks and cars), the
// target slot, the milestone and the start pose. Pure function of its inputs; thread-safe.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "render/image.h"
#include "scenario/scenario.h"

namespace parkrl {

struct BirdseyeStyle {
  double px_per_m = 16.0;
  int margin_px = 12;
  int caption_px = 28;  // band for the caption at the top; 0 for none
  std::optional<Bounds2> window_m;  // the part of the lot to draw (default: all of it)
  // Moving traffic: every vehicle's whole track, and its car where it is
  // at this time (s after the reset; none while it is out of the lot).
  double traffic_time_s = 0.0;
  // Reactive traffic: each vehicle's own track time instead (one per vehicle).
  std::vector<double> traffic_track_s;
};

// The drawing colours (BGR), public so tests can look for them.
namespace palette {
inline constexpr Image::Bgr kGround{58, 58, 58};
inline constexpr Image::Bgr kLane{92, 92, 92};
inline constexpr Image::Bgr kSlotLine{235, 235, 235};
inline constexpr Image::Bgr kTarget{60, 200, 60};
inline constexpr Image::Bgr kParkedCar{200, 120, 40};
inline constexpr Image::Bgr kWall{30, 30, 30};
inline constexpr Image::Bgr kPillar{20, 20, 160};
inline constexpr Image::Bgr kMilestone{0, 170, 255};
inline constexpr Image::Bgr kStart{60, 60, 230};
inline constexpr Image::Bgr kTrafficTrack{170, 110, 230};
inline constexpr Image::Bgr kTrafficCar{210, 150, 255};
inline constexpr Image::Bgr kPedestrianTrack{60, 190, 230};
inline constexpr Image::Bgr kPedestrian{0, 230, 255};
}  // namespace palette

// Maps ground-frame metres to pixel coordinates of a drawing of `bounds`.
struct PixelFrame {
  Bounds2 bounds;
  BirdseyeStyle style;
  int width_px() const;
  int height_px() const;
  Vec2 to_px(const Vec2& p_m) const;  // (column, row), +Y up in the image
};

PixelFrame pixel_frame(const Scenario& scenario, const BirdseyeStyle& style);
Image draw_scenario(const Scenario& scenario, const BirdseyeStyle& style, const std::string& caption);

}  // namespace parkrl
