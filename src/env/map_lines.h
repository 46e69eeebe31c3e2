// Lines from the map drawn into a scan. Where the map says there is an edge
// that the lot has nothing physical at (a roadside space without a curb, a
// yard's bounds in open ground), the rays see nothing there and the action
// mask does not stop the car at it. A drawn line ends each ray that meets it
// before the ray's own hit, as a wall or curb there would, so the mask and
// the policy see the edge. Pure.
#pragma once

#include "core/geometry.h"
#include "scenario/ray_layout.h"
#include "sim/scan.h"

namespace parkrl {

// Shortens each ray of `scan` (taken with `layout` from the body pose `body`,
// world frame) that meets the segment `a`-`b` (world frame) before its own
// hit; such a ray's hit_static becomes Scan::kMapLine.
void draw_map_line(const Vec2& a, const Vec2& b, const Pose2& body, const RayLayout& layout, Scan* scan);

// The lot's bounds (Scenario::bounds, where the episode ends out of bounds)
// drawn as lines into every ray, whatever its mount height: a car leaving
// the bounds is out of the lot as at a wall (EnvConfig::map_lot_bounds).
// Only the sides that come within `within_m` of the box `near` are drawn
// (all four with an infinite `within_m`).
void draw_lot_bounds(const Bounds2& bounds, const OrientedBox& near, double within_m, const Pose2& body,
                     const RayLayout& layout, Scan* scan);

}  // namespace parkrl
