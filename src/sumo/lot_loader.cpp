#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "sumo/input_limits.h"
#include "sumo/placement.h"
#include "sumo/readers.h"

#include "xml_util.h"

namespace parkrl {

double LaneSpec::geometry_factor() const {
  const double drawn = polyline_length_m(shape_m);
  return length_m > 0.0 ? drawn / length_m : 1.0;
}

const char* to_string(StaticKind kind) {
  switch (kind) {
    case StaticKind::kWall: return "wall";
    case StaticKind::kCurb: return "curb";
    case StaticKind::kPillar: return "pillar";
    case StaticKind::kParkedCar: return "parked_car";
  }
  return "?";
}

const LaneSpec* LotSpec::find_lane(const std::string& id) const {
  for (const LaneSpec& lane : lanes) {
    if (lane.id == id) return &lane;
  }
  return nullptr;
}

const MarkerSpec* LotSpec::find_marker(const std::string& type) const {
  for (const MarkerSpec& m : markers) {
    if (m.type == type) return &m;
  }
  return nullptr;
}

int LotSpec::find_slot(const std::string& id) const {
  for (size_t i = 0; i < slots.size(); ++i) {
    if (slots[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// SUMO positions below zero count from the lane's end.
double resolve_lane_pos(double pos_m, double lane_length_m) { return pos_m < 0.0 ? pos_m + lane_length_m : pos_m; }

void resolve_positions(ParkingAreaSpec& area, const LaneSpec& lane, const std::string& file) {
  if (std::isnan(area.end_pos_m)) area.end_pos_m = lane.length_m;
  area.start_pos_m = resolve_lane_pos(area.start_pos_m, lane.length_m);
  area.end_pos_m = resolve_lane_pos(area.end_pos_m, lane.length_m);
  const bool inside = area.start_pos_m >= 0.0 && area.end_pos_m <= lane.length_m + 1e-9;
  if (area.friendly_pos) {
    area.start_pos_m = std::clamp(area.start_pos_m, 0.0, lane.length_m);
    area.end_pos_m = std::clamp(area.end_pos_m, 0.0, lane.length_m);
  } else if (!inside) {
    throw_input_error(file, area.line,
                      "<parkingArea>: parkingArea '" + area.id + "' spans " + std::to_string(area.start_pos_m) + " to " +
                          std::to_string(area.end_pos_m) + " m on lane '" + lane.id + "' of length " +
                          std::to_string(lane.length_m) + " m (set friendlyPos to clamp)");
  }
  if (area.end_pos_m <= area.start_pos_m) {
    throw_input_error(file, area.line, "<parkingArea>: parkingArea '" + area.id + "' has endPos <= startPos");
  }
}

OrientedBox rectangle_from_poly(const RawPoly& poly, const std::string& file) {
  Polyline pts = poly.shape_m;
  if (pts.size() == 5 && (pts.front() - pts.back()).norm() < 1e-6) pts.pop_back();
  auto fail = [&](const std::string& what) {
    throw_input_error(file, poly.line, "<poly>: poly '" + poly.id + "' of type " + poly.type + " " + what);
  };
  if (pts.size() != 4) fail("must be a rectangle of 4 corners, found " + std::to_string(pts.size()) + " points");
  const Vec2 e0 = pts[1] - pts[0];
  const Vec2 e1 = pts[2] - pts[1];
  const bool rectangle = (pts[2] - pts[3] - e0).norm() < 1e-3 && std::abs(e0.dot(e1)) < 1e-3 * e0.norm() * e1.norm();
  if (!rectangle || e0.norm() <= 0.0 || e1.norm() <= 0.0) fail("must be a rectangle, its corners are not");
  const Vec2 centre = 0.25 * (pts[0] + pts[1] + pts[2] + pts[3]);
  // Length along the longer side.
  if (e0.norm() >= e1.norm()) return {centre, std::atan2(e0.y(), e0.x()), e0.norm(), e1.norm()};
  return {centre, std::atan2(e1.y(), e1.x()), e1.norm(), e0.norm()};
}

// The lot's walls, curbs and pillars (polys of parkrl's types; others are
// decoration) and its markers.
void add_statics(const AdditionalContent& additional, const std::string& additional_file, LotSpec* out) {
  LotSpec& lot = *out;
  for (const RawPoly& poly : additional.polys) {
    StaticKind kind;
    if (poly.type == "parkrl.wall") {
      kind = StaticKind::kWall;
    } else if (poly.type == "parkrl.curb") {
      kind = StaticKind::kCurb;
    } else if (poly.type == "parkrl.pillar") {
      kind = StaticKind::kPillar;
    } else {
      continue;  // decoration, not an obstacle
    }
    lot.walls.push_back({poly.id, kind, rectangle_from_poly(poly, additional_file)});
  }
  for (const MarkerSpec& m : additional.markers) {
    if (m.type.rfind("parkrl.", 0) == 0) lot.markers.push_back(m);
  }
}

// Everything the lot holds, with a metre around it, within the lot extent's bound.
void set_bounds(const std::string& additional_file, LotSpec* out) {
  LotSpec& lot = *out;
  lot.bounds = Bounds2::empty();
  for (const LaneSpec& lane : lot.lanes) {
    for (const OrientedBox& strip : polyline_strips(lane.shape_m, lane.width_m)) lot.bounds.expand(strip);
  }
  for (const SlotSpec& s : lot.slots) lot.bounds.expand(s.box);
  for (const StaticBox& w : lot.walls) lot.bounds.expand(w.box);
  for (const MarkerSpec& m : lot.markers) lot.bounds.expand(m.position_m);
  constexpr double kMargin_m = 1.0;
  lot.bounds.min_m -= Vec2(kMargin_m, kMargin_m);
  lot.bounds.max_m += Vec2(kMargin_m, kMargin_m);
  const Vec2 extent = lot.bounds.max_m - lot.bounds.min_m;
  if (extent.x() > sumo_limits::kMaxLotExtentM || extent.y() > sumo_limits::kMaxLotExtentM) {
    throw_input_error(additional_file, 0,
                      "the lot spans " + std::to_string(static_cast<long>(extent.x())) + " x " +
                          std::to_string(static_cast<long>(extent.y())) + " m (lanes, slots and polys), beyond the bound of " +
                          std::to_string(static_cast<long>(sumo_limits::kMaxLotExtentM)) + " m a side (docs/input_limits.md)");
  }
}

}  // namespace

LotSpec build_lot(std::string name, std::vector<LaneSpec> lanes, const AdditionalContent& additional,
                  const std::string& additional_file) {
  LotSpec lot;
  lot.name = std::move(name);
  lot.lanes = std::move(lanes);
  lot.additional_file = additional_file;
  // Hash lookups: a linear search per slot made 20,000 spaces cost seconds.
  std::unordered_map<std::string, const LaneSpec*> lane_by_id;
  for (const LaneSpec& lane : lot.lanes) lane_by_id.emplace(lane.id, &lane);
  std::unordered_set<std::string> slot_ids;
  std::unordered_map<std::string, int> area_lines;
  for (size_t a = 0; a < additional.areas.size(); ++a) {
    ParkingAreaSpec area = additional.areas[a];
    if (const auto [it, fresh] = area_lines.emplace(area.id, area.line); !fresh) {
      throw_input_error(additional_file, area.line,
                        "<parkingArea>: parkingArea id '" + area.id + "' given twice, first on line " + std::to_string(it->second));
    }
    const auto found = lane_by_id.find(area.lane_id);
    const LaneSpec* lane = found == lane_by_id.end() ? nullptr : found->second;
    if (lane == nullptr) {
      throw_input_error(additional_file, area.line,
                        "<parkingArea>: parkingArea '" + area.id + "' is on unknown lane '" + area.lane_id + "'");
    }
    resolve_positions(area, *lane, additional_file);
    const std::vector<RawSpace>& spaces = additional.spaces[a];
    if (area.roadside_capacity == 0 && spaces.empty()) {
      throw_input_error(additional_file, area.line,
                        "<parkingArea>: parkingArea '" + area.id + "' has capacity 0 (roadsideCapacity 0 and no <space>)");
    }
    if (lot.slots.size() + area.roadside_capacity + spaces.size() > static_cast<size_t>(sumo_limits::kMaxSlotsPerLot)) {
      throw_input_error(additional_file, area.line,
                        "<parkingArea>: parkingArea '" + area.id + "' takes the lot beyond " +
                            std::to_string(sumo_limits::kMaxSlotsPerLot) + " slots (docs/input_limits.md)");
    }
    int index = 0;
    auto add_slot = [&](const OrientedBox& box, const std::string& space_name, bool roadside) {
      SlotSpec slot;
      slot.id = area.id + "/" + (space_name.empty() ? std::to_string(index) : space_name);
      if (!slot_ids.insert(slot.id).second) {
        throw_input_error(additional_file, area.line, "<parkingArea>: duplicate space id '" + slot.id + "'");
      }
      slot.area_id = area.id;
      slot.lane_id = area.lane_id;
      slot.index_in_area = index++;
      slot.roadside = roadside;
      slot.box = box;
      area.slot_indices.push_back(static_cast<int>(lot.slots.size()));
      lot.slots.push_back(std::move(slot));
    };
    // SUMO numbers the roadside lots first, then the <space> elements.
    for (const OrientedBox& box : roadside_footprints(area, *lane)) add_slot(box, "", true);
    for (const RawSpace& s : spaces) {
      add_slot(space_footprint(s.position_m, s.angle_deg, s.width_m, s.length_m), s.name, false);
    }
    lot.areas.push_back(std::move(area));
  }
  if (lot.slots.empty()) throw_input_error(additional_file, 0, "the lot has no parkingArea with spaces");

  add_statics(additional, additional_file, &lot);
  set_bounds(additional_file, &lot);
  return lot;
}

LotSpec load_lot(const std::string& net_file, const std::string& additional_file) {
  std::vector<LaneSpec> lanes = read_net_lanes(sumo_xml::read_text_file(net_file), net_file);
  const AdditionalContent additional = read_additional(sumo_xml::read_text_file(additional_file), additional_file);
  std::string name = std::filesystem::path(additional_file).stem().stem().string();
  LotSpec lot = build_lot(std::move(name), std::move(lanes), additional, additional_file);
  lot.net_file = net_file;
  return lot;
}

LotSpec load_lot_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw_input_error(dir, 0, "lot folder not found");
  std::string net, add;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    auto ends_with = [&](const std::string& suffix) {
      return file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (ends_with(".net.xml")) {
      if (!net.empty()) throw_input_error(dir, 0, "more than one .net.xml; name the files explicitly");
      net = entry.path().string();
    } else if (ends_with(".add.xml")) {
      if (!add.empty()) throw_input_error(dir, 0, "more than one .add.xml; name the files explicitly");
      add = entry.path().string();
    }
  }
  if (net.empty()) throw_input_error(dir, 0, "no .net.xml in the lot folder");
  if (add.empty()) throw_input_error(dir, 0, "no .add.xml in the lot folder");
  return load_lot(net, add);
}

}  // namespace parkrl
