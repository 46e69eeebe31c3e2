// LotSpec: what parkrl reads from a SUMO lot (net + additional file):
// lanes, parking areas with their slots, walls and curbs, marker POIs.
// Plain values; thread-safe to share once built.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace parkrl {

using Params = std::map<std::string, std::string>;

// A drivable lane of the net (internal lanes are skipped).
struct LaneSpec {
  std::string id;
  std::string edge_id;
  double width_m = 3.2;   // SUMO_const_laneWidth when the net gives none
  double length_m = 0.0;  // SUMO's lane length (positions are measured in it)
  double speed_m_s = 13.89;
  Polyline shape_m;       // centre line, ground frame
  // SUMO scales lane positions onto the drawn shape by this factor
  // (MSLane::interpolateLanePosToGeometryPos).
  double geometry_factor() const;
};

enum class StaticKind { kWall, kCurb, kPillar, kParkedCar };
const char* to_string(StaticKind kind);

// A static obstacle as an oriented box in the ground frame.
struct StaticBox {
  std::string id;
  StaticKind kind = StaticKind::kWall;
  OrientedBox box;
};

// One parking space. `box.heading_rad` is the heading of a car as SUMO parks
// it there (its front at `sumo_front_m()`); `box` is that car's footprint when
// its length equals the slot length.
struct SlotSpec {
  std::string id;       // "<parkingArea id>/<space name or index>"
  std::string area_id;
  std::string lane_id;  // the lane of its parkingArea
  int index_in_area = 0;
  bool roadside = false;  // placed from roadsideCapacity (else a <space>)
  OrientedBox box;

  Vec2 sumo_front_m() const { return box.centre_m + 0.5 * box.length_m * heading_dir(box.heading_rad); }
};

// A <parkingArea> with the attributes SUMO 1.15 accepts.
struct ParkingAreaSpec {
  std::string id;
  std::string lane_id;
  double start_pos_m = 0.0;
  double end_pos_m = 0.0;
  int roadside_capacity = 0;
  bool on_road = false;
  bool friendly_pos = false;
  bool lefthand = false;  // accepted and, as in SUMO 1.15, without effect
  double width_m = 3.2;
  double length_m = 0.0;  // 0: SUMO's default (the roadside spacing)
  double angle_deg = 0.0;
  std::string name;
  std::string lines;
  std::string depart_pos;
  Params params;
  std::vector<int> slot_indices;  // into LotSpec::slots
  int line = 0;                   // line in the additional file
};

// A <poi> that marks something for parkrl (type "parkrl.start",
// "parkrl.milestone", ...). `heading_rad` comes from SUMO's angle
// (0 = north, clockwise).
struct MarkerSpec {
  std::string id;
  std::string type;
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
  Params params;
};

struct LotSpec {
  std::string name;
  std::string net_file;
  std::string additional_file;
  std::vector<LaneSpec> lanes;
  std::vector<ParkingAreaSpec> areas;
  std::vector<SlotSpec> slots;
  std::vector<StaticBox> walls;  // walls, curbs, pillars from <poly> elements
  std::vector<MarkerSpec> markers;
  Bounds2 bounds;  // everything above, plus a margin

  const LaneSpec* find_lane(const std::string& id) const;
  const MarkerSpec* find_marker(const std::string& type) const;
  int find_slot(const std::string& id) const;  // -1 when absent
};

// SUMO angles are navigation degrees (0 = north, clockwise).
inline double navi_deg_to_heading_rad(double navi_deg) { return wrap_angle_rad(deg_to_rad(90.0 - navi_deg)); }
inline double heading_rad_to_navi_deg(double heading_rad) { return wrap_deg_360(90.0 - rad_to_deg(heading_rad)); }

}  // namespace parkrl
