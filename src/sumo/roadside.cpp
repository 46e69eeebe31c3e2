#include <cmath>

#include "sumo/placement.h"

namespace parkrl {

OrientedBox space_footprint(const Vec2& sumo_xy_m, double sumo_angle_deg, double width_m, double length_m) {
  const double heading_rad = wrap_angle_rad(deg_to_rad(sumo_angle_deg - 90.0));
  const Vec2 centre = sumo_xy_m - 0.5 * length_m * heading_dir(heading_rad);
  return {centre, heading_rad, length_m, width_m};
}

SumoSpace footprint_to_space(const OrientedBox& footprint) {
  const Vec2 front = footprint.centre_m + 0.5 * footprint.length_m * heading_dir(footprint.heading_rad);
  return {front, wrap_deg_360(rad_to_deg(footprint.heading_rad) + 90.0)};
}

std::vector<OrientedBox> roadside_footprints(const ParkingAreaSpec& area, const LaneSpec& lane) {
  std::vector<OrientedBox> out;
  if (area.roadside_capacity <= 0) return out;
  const double factor = lane.geometry_factor();
  // MSParkingArea: the lane piece [startPos, endPos], moved to the right by
  // half the lane and half the area width (unless onRoad); `lefthand` is
  // ignored by SUMO 1.15.
  Polyline shape = polyline_subpart(lane.shape_m, area.start_pos_m * factor, area.end_pos_m * factor);
  if (!area.on_road) shape = polyline_offset_right(shape, 0.5 * lane.width_m + 0.5 * area.width_m);
  const double space_dim_m = (area.end_pos_m - area.start_pos_m) / area.roadside_capacity * factor;
  const double length_m = area.length_m > 0.0 ? area.length_m : space_dim_m;
  const double angle_deg = area.angle_deg;
  const double angle_rad = deg_to_rad(angle_deg);
  for (int i = 0; i < area.roadside_capacity; ++i) {
    const Vec2 f = polyline_point_at(shape, space_dim_m * i);
    const Vec2 s = polyline_point_at(shape, space_dim_m * (i + 1));
    const Vec2 along = (s - f).normalized();
    const Vec2 left(-along.y(), along.x());
    const double lane_heading_rad = std::atan2(along.y(), along.x());
    const double heading_rad = wrap_angle_rad(lane_heading_rad + angle_rad);
    Vec2 front;
    if (angle_deg == 0.0) {
      front = s;  // parallel parking: the car's front at the end of its space
    } else {
      front = 0.5 * (f + s);
      if (angle_deg > 0.0) {
        // Angled: the front moves towards the lane so that the car's near
        // corner stays on the area's inner edge.
        front += 0.5 * area.width_m * (1.0 - std::abs(std::cos(angle_rad))) * left;
        if (angle_deg > 180.0) front += length_m * heading_dir(heading_rad);
      }
    }
    out.push_back({front - 0.5 * length_m * heading_dir(heading_rad), heading_rad, length_m, area.width_m});
  }
  return out;
}

}  // namespace parkrl
