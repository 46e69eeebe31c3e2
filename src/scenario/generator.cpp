#include "scenario/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.h"
#include "core/rng.h"
#include "scenario/occupancy.h"
#include "scenario/vehicle_presets.h"
#include "sumo/readers.h"

#include "parking_manoeuvres.h"
#include "range_draw.h"
#include "traffic_departures.h"

namespace parkrl {

LotSpec load_spec_lot(const ScenarioSpec& spec) {
  if (!spec.lot.dir.empty()) return load_lot_dir(spec.lot.dir);
  return load_lot(spec.lot.net_file, spec.lot.additional_file);
}

namespace {

// A length for messages: centimetres, as sizes are given.
std::string format_m(double m) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", m);
  return buf;
}

// Parallel slots lie within about 25 degrees of their lane (cos 25 deg = 0.906).
constexpr double kParallelSlotCos = 0.9;

struct LaneHit {
  const ScenarioLane* lane = nullptr;
  PolylineProjection projection;
};

LaneHit nearest_lane(const std::vector<ScenarioLane>& lanes, const Vec2& p) {
  LaneHit best;
  best.projection.distance_m = INFINITY;
  for (const ScenarioLane& lane : lanes) {
    const PolylineProjection proj = polyline_project(lane.shape_m, p);
    if (proj.distance_m < best.projection.distance_m) best = {&lane, proj};
  }
  return best;
}

// Moves and resizes the slots of each parking area as the spec asks: rows
// keep their spacing in proportion to the slot size, and the side of each
// slot that faces its lane stays where it was (plus the aisle offset).
std::vector<ScenarioSlot> vary_slots(const LotSpec& lot, const std::vector<ScenarioLane>& lanes,
                                     const SlotVariation& variation, Rng& rng) {
  std::vector<ScenarioSlot> slots;
  slots.reserve(lot.slots.size());
  for (const SlotSpec& s : lot.slots) slots.push_back({s.id, s.area_id, s.lane_id, s.box, false});
  // 0: keep the lot's own size.
  const double width_m = variation.width_m ? draw(*variation.width_m, rng) : 0.0;
  const double length_m = variation.length_m ? draw(*variation.length_m, rng) : 0.0;
  const double aisle_offset_m = draw(variation.aisle_offset_m, rng);
  if (width_m == 0.0 && length_m == 0.0 && aisle_offset_m == 0.0) return slots;
  for (const ParkingAreaSpec& area : lot.areas) {
    const std::vector<int>& idx = area.slot_indices;
    const OrientedBox& first = lot.slots[idx.front()].box;
    Vec2 row = Vec2(-std::sin(first.heading_rad), std::cos(first.heading_rad));
    if (idx.size() >= 2) {
      const Vec2 d = lot.slots[idx.back()].box.centre_m - first.centre_m;
      if (d.norm() > 1e-6) row = d.normalized();
    }
    Vec2 anchor = Vec2::Zero();
    for (int i : idx) anchor += lot.slots[i].box.centre_m;
    anchor /= static_cast<double>(idx.size());
    // The normal of the row that points away from the lane.
    Vec2 away(-row.y(), row.x());
    const LaneHit hit = nearest_lane(lanes, anchor);
    if ((anchor - hit.projection.point_m).dot(away) < 0.0) away = -away;
    for (int i : idx) {
      const OrientedBox& old_box = lot.slots[i].box;
      OrientedBox box = old_box;
      box.width_m = width_m > 0.0 ? width_m : old_box.width_m;
      box.length_m = length_m > 0.0 ? length_m : old_box.length_m;
      const Vec2 h = heading_dir(old_box.heading_rad);
      const Vec2 l(-h.y(), h.x());
      auto extent = [&](const Vec2& axis, double len, double wid) {
        return std::abs(axis.dot(h)) * len + std::abs(axis.dot(l)) * wid;
      };
      const Vec2 rel = old_box.centre_m - anchor;
      const double along = rel.dot(row);
      const double scale = extent(row, box.length_m, box.width_m) / extent(row, old_box.length_m, old_box.width_m);
      const double grow_away = 0.5 * (extent(away, box.length_m, box.width_m) - extent(away, old_box.length_m, old_box.width_m));
      box.centre_m = anchor + along * scale * row + (rel - along * row) + (grow_away + aisle_offset_m) * away;
      slots[static_cast<size_t>(i)].box = box;
    }
  }
  return slots;
}

// The middle of the slot edge nearest the slot's lane, the heading that
// drives into the slot from there, and whether the slot is parallel to it.
struct SlotApproach {
  Vec2 aisle_end_m;
  double into_heading_rad;
  bool parallel;
  Vec2 lane_point_m;
  double lane_heading_rad;
};

SlotApproach approach(const OrientedBox& slot, const std::vector<ScenarioLane>& lanes) {
  const LaneHit hit = nearest_lane(lanes, slot.centre_m);
  const Vec2 lane_dir = polyline_dir_at(hit.lane->shape_m, hit.projection.s_m);
  const Vec2 h = heading_dir(slot.heading_rad);
  const Vec2 l(-h.y(), h.x());
  const Vec2 to_lane = hit.projection.point_m - slot.centre_m;
  const bool parallel = std::abs(h.dot(lane_dir)) > kParallelSlotCos;
  const Vec2 axis = parallel ? l : h;
  const double half = parallel ? 0.5 * slot.width_m : 0.5 * slot.length_m;
  const Vec2 out = axis.dot(to_lane) >= 0.0 ? axis : Vec2(-axis);
  const Vec2 aisle_end = slot.centre_m + half * out;
  const double into = parallel ? std::atan2(lane_dir.y(), lane_dir.x()) : std::atan2(-out.y(), -out.x());
  const PolylineProjection end_proj = polyline_project(hit.lane->shape_m, aisle_end);
  return {aisle_end, into, parallel, end_proj.point_m, std::atan2(lane_dir.y(), lane_dir.x())};
}

OrientedBox footprint(const Pose2& pose, const VehicleDims& v) {
  return {pose.position(), pose.heading_rad, v.length_m, v.width_m};
}

OrientedBox inflate(OrientedBox b, double margin_m) {
  b.length_m += 2.0 * margin_m;
  b.width_m += 2.0 * margin_m;
  return b;
}

bool hits_any(const OrientedBox& box, const std::vector<StaticBox>& statics) {
  return std::any_of(statics.begin(), statics.end(), [&](const StaticBox& s) { return overlaps(box, s.box); });
}

std::vector<OrientedBox> lane_corridors(const std::vector<ScenarioLane>& lanes) {
  std::vector<OrientedBox> boxes;
  for (const ScenarioLane& lane : lanes) {
    const std::vector<OrientedBox> strips = polyline_strips(lane.shape_m, lane.width_m);
    boxes.insert(boxes.end(), strips.begin(), strips.end());
  }
  return boxes;
}

// A parked car fits its slot with this much to spare on each side,
// whatever size was drawn.
constexpr double kParkedCarSpareM = 0.05;
// Pillars keep this far from the target slot and from the start footprint,
// and a pillar that finds no free place in this many draws is left out.
constexpr double kPillarTargetMarginM = 0.3;
constexpr double kPillarStartMarginM = 0.5;
constexpr int kPillarTries = 30;
// A target slot overlapping an obstacle by less than this is still free
// (parked cars drawn at the slot's own size touch its edges).
constexpr double kTargetOverlapToleranceM = 0.02;

// The scenario's fields that no draw decides.
Scenario scenario_frame(const LotSpec& lot, const ScenarioSpec& spec, const VehicleDims& vehicle) {
  Scenario sc;
  sc.spec_name = spec.name;
  sc.lot_name = lot.name;
  sc.net_file = lot.net_file;
  sc.bounds = lot.bounds;
  sc.vehicle = vehicle;
  sc.sensor = spec.sensor;
  sc.direction = spec.direction;
  for (const LaneSpec& l : lot.lanes) sc.lanes.push_back({l.id, l.edge_id, l.width_m, l.length_m, l.shape_m});
  return sc;
}

// A start pose with the spec's position and heading noise.
Pose2 noisy_start(Pose2 p, const StartSpec& start, Rng& rng) {
  const double noise_m = start.position_noise_m;
  p.x_m += noise_m > 0.0 ? rng.uniform(-noise_m, noise_m) : 0.0;
  p.y_m += noise_m > 0.0 ? rng.uniform(-noise_m, noise_m) : 0.0;
  const double hn = start.heading_noise_deg;
  p.heading_rad = wrap_angle_rad(p.heading_rad + (hn > 0.0 ? deg_to_rad(rng.uniform(-hn, hn)) : 0.0));
  return p;
}

// The target slot's index, or -1 when no slot is free.
int choose_target(Scenario& sc, const LotSpec& lot, const TargetSpec& spec, Rng& rng) {
  if (spec.choice == TargetChoice::kId) {
    const int target = lot.find_slot(spec.id);
    sc.slots[target].occupied = false;
    return target;
  }
  std::vector<int> free;
  for (size_t i = 0; i < sc.slots.size(); ++i) {
    if (!sc.slots[i].occupied) free.push_back(static_cast<int>(i));
  }
  if (free.empty()) return -1;
  if (spec.choice == TargetChoice::kAnyFree) return free[rng.uniform_index(free.size())];
  int target = -1;
  double best = INFINITY;
  for (int i : free) {
    const double d = (sc.slots[i].box.centre_m - sc.start.position()).norm();
    if (d < best) best = d, target = i;
  }
  return target;
}

// The target, its aisle end and its goal headings for the spec's direction.
SlotApproach set_target(Scenario& sc, int target) {
  const ScenarioSlot& slot = sc.slots[target];
  const SlotApproach app = approach(slot.box, sc.lanes);
  sc.target.slot = target;
  sc.target.box = slot.box;
  sc.target.aisle_end_m = app.aisle_end_m;
  const double fwd = wrap_angle_rad(app.into_heading_rad);
  const double rev = wrap_angle_rad(app.into_heading_rad + kPi);
  switch (sc.direction) {
    case ParkingDirection::kForward: sc.target.goal_headings_rad = {fwd}; break;
    case ParkingDirection::kReverse: sc.target.goal_headings_rad = {app.parallel ? fwd : rev}; break;
    case ParkingDirection::kEither: sc.target.goal_headings_rad = {fwd, rev}; break;
  }
  return app;
}

// Start poses that depend on the target: on the lane upstream of it, or in
// front of the slot. Returns why not when the drawn distance leaves the lane.
std::string place_start_near_target(Scenario& sc, const StartSpec& start, const SlotApproach& app, Rng& rng) {
  if (start.mode == StartMode::kLane || start.mode == StartMode::kPath) {
    const LaneHit hit = nearest_lane(sc.lanes, app.aisle_end_m);
    const double s = hit.projection.s_m - draw(start.distance_m, rng);
    const double lane_len = polyline_length_m(hit.lane->shape_m);
    if (s < 0.0 || s > lane_len) return "start distance falls off lane '" + hit.lane->id + "'";
    const Vec2 dir = polyline_dir_at(hit.lane->shape_m, s);
    const Vec2 p = polyline_point_at(hit.lane->shape_m, s) + draw(start.lateral_m, rng) * Vec2(-dir.y(), dir.x());
    sc.start = noisy_start({p.x(), p.y(), std::atan2(dir.y(), dir.x())}, start, rng);
  }
  if (start.mode == StartMode::kSlot) {
    const double fwd = wrap_angle_rad(app.into_heading_rad);
    const double rev = wrap_angle_rad(app.into_heading_rad + kPi);
    const Vec2 into = heading_dir(fwd);
    const Vec2 p = app.aisle_end_m - draw(start.distance_m, rng) * into +
                   draw(start.lateral_m, rng) * Vec2(-into.y(), into.x());
    const bool backing_in = sc.direction == ParkingDirection::kReverse && !app.parallel;
    sc.start = noisy_start({p.x(), p.y(), backing_in ? rev : fwd}, start, rng);
  }
  return "";
}

void place_milestone(Scenario& sc, const LotSpec& lot, const MilestoneSpec& spec, const SlotApproach& app) {
  sc.milestone_radius_m = spec.radius_m;
  switch (spec.mode) {
    case MilestoneMode::kAuto: sc.milestone_m = app.lane_point_m; break;
    case MilestoneMode::kFixed: sc.milestone_m = spec.point_m; break;
    case MilestoneMode::kMarker: {
      const MarkerSpec* m = lot.find_marker("parkrl.milestone");
      sc.milestone_m = m->position_m;
      if (auto it = m->params.find("radius_m"); it != m->params.end()) sc.milestone_radius_m = std::stod(it->second);
      break;
    }
  }
}

// A car in every occupied slot, of the recorded or a drawn size, jittered
// within its slot and sometimes turned around.
void place_parked_cars(Scenario& sc, const std::vector<SlotOccupancy>& occupancy, const ParkedCarSpec& pc, Rng& rng) {
  for (size_t i = 0; i < sc.slots.size(); ++i) {
    if (!sc.slots[i].occupied) continue;
    const OrientedBox& slot = sc.slots[i].box;
    const SlotOccupancy& occ = occupancy[i];
    // In a slot too small for any car (a SUMO space may be a few cm) the
    // car shrinks to a post of the spare's size, never to a box ODE refuses.
    const double len = std::max(
        kParkedCarSpareM,
        std::min(occ.length_m > 0.0 ? occ.length_m : draw(pc.length_m, rng), slot.length_m - kParkedCarSpareM));
    const double wid = std::max(
        kParkedCarSpareM,
        std::min(occ.width_m > 0.0 ? occ.width_m : draw(pc.width_m, rng), slot.width_m - kParkedCarSpareM));
    const double room_lat = std::max(0.0, 0.5 * (slot.width_m - wid) - kParkedCarSpareM);
    const double room_lon = std::max(0.0, 0.5 * (slot.length_m - len) - kParkedCarSpareM);
    const double lat = std::min(pc.lateral_jitter_m, room_lat);
    const double lon = std::min(pc.longitudinal_jitter_m, room_lon);
    const Vec2 h = heading_dir(slot.heading_rad);
    const Vec2 l(-h.y(), h.x());
    OrientedBox car;
    car.centre_m = slot.centre_m + (lat > 0.0 ? rng.uniform(-lat, lat) : 0.0) * l + (lon > 0.0 ? rng.uniform(-lon, lon) : 0.0) * h;
    car.length_m = len;
    car.width_m = wid;
    const double hj = pc.heading_jitter_deg;
    car.heading_rad = slot.heading_rad + (hj > 0.0 ? deg_to_rad(rng.uniform(-hj, hj)) : 0.0);
    if (rng.bernoulli(pc.flip_probability)) car.heading_rad += kPi;
    car.heading_rad = wrap_angle_rad(car.heading_rad);
    sc.statics.push_back({parked_car_id(sc.slots[i].id), StaticKind::kParkedCar, car});
  }
}

// Pillars stand among the slots (where they are in the way), not on the
// lanes or beyond the curbs, and leave the target and the start free.
void place_pillars(Scenario& sc, const ObstacleSpec& obstacles, const OrientedBox& target_box,
                   const OrientedBox& start_box, Rng& rng) {
  const int pillars = static_cast<int>(std::lround(draw(obstacles.count, rng)));
  const std::vector<OrientedBox> corridors = lane_corridors(sc.lanes);
  Bounds2 slot_area = Bounds2::empty();
  for (const ScenarioSlot& s : sc.slots) slot_area.expand(s.box);
  for (int k = 0; k < pillars; ++k) {
    for (int tries = 0; tries < kPillarTries; ++tries) {
      const double size = draw(obstacles.size_m, rng);
      const Vec2 p(rng.uniform(slot_area.min_m.x(), slot_area.max_m.x()), rng.uniform(slot_area.min_m.y(), slot_area.max_m.y()));
      const OrientedBox pillar{p, 0.0, size, size};
      const bool blocked =
          hits_any(pillar, sc.statics) || overlaps(pillar, inflate(target_box, kPillarTargetMarginM)) ||
          overlaps(pillar, inflate(start_box, kPillarStartMarginM)) ||
          std::any_of(corridors.begin(), corridors.end(), [&](const OrientedBox& c) { return overlaps(pillar, c); });
      if (!blocked) {
        sc.statics.push_back({"pillar:" + std::to_string(k), StaticKind::kPillar, pillar});
        break;
      }
    }
  }
}

// Why the scenario cannot be driven ("" when it can): the target is
// blocked, or the start collides or leaves the lot.
std::string infeasibility(const Scenario& sc, const OrientedBox& start_box) {
  if (hits_any(inflate(sc.target.box, -kTargetOverlapToleranceM), sc.statics)) {
    return "target slot '" + sc.slots[sc.target.slot].id + "' overlaps an obstacle";
  }
  if (hits_any(start_box, sc.statics)) return "start pose collides with an obstacle";
  for (const Vec2& c : start_box.corners()) {
    if (!sc.bounds.contains(c)) return "start pose leaves the lot bounds";
  }
  return "";
}

struct Attempt {
  std::optional<Scenario> scenario;
  std::string why_not;
  double path_remaining = 1.0;  // start.mode path: where on the path the car starts
};

// One draw of a scenario, stage by stage; the stages draw from `rng` in
// this order, which the same-seed tests pin.
Attempt generate_once(const LotSpec& lot, const ScenarioSpec& spec, const VehicleDims& vehicle,
                      const std::vector<OccupancySnapshot>& snapshots, Rng& rng) {
  Attempt result;
  Scenario sc = scenario_frame(lot, spec, vehicle);
  // 1. Slots and occupancy.
  sc.slots = vary_slots(lot, sc.lanes, spec.slots, rng);
  const std::vector<SlotOccupancy> occupancy =
      draw_occupancy(spec.occupancy, static_cast<int>(sc.slots.size()), snapshots, rng);
  for (size_t i = 0; i < sc.slots.size(); ++i) sc.slots[i].occupied = occupancy[i].occupied;
  // 2. Start pose when it does not depend on the target.
  if (spec.start.mode == StartMode::kFixed) sc.start = noisy_start(spec.start.pose, spec.start, rng);
  if (spec.start.mode == StartMode::kMarker) {
    const MarkerSpec* m = lot.find_marker("parkrl.start");
    sc.start = noisy_start({m->position_m.x(), m->position_m.y(), m->heading_rad}, spec.start, rng);
  }
  // 3. Target.
  const int target = choose_target(sc, lot, spec.target, rng);
  if (target < 0) {
    result.why_not = "no free slot";
    return result;
  }
  const SlotApproach app = set_target(sc, target);
  // The strict criterion wants the footprint in the slot: a slot smaller
  // than the car can never be parked in.
  if (sc.target.box.length_m < vehicle.length_m || sc.target.box.width_m < vehicle.width_m) {
    result.why_not = "the target slot (" + format_m(sc.target.box.width_m) + " x " + format_m(sc.target.box.length_m) +
                     " m) is smaller than the vehicle (" + format_m(vehicle.width_m) + " x " +
                     format_m(vehicle.length_m) + " m)";
    return result;
  }
  // 4. Start pose on the lane or in front of the target.
  result.why_not = place_start_near_target(sc, spec.start, app, rng);
  if (!result.why_not.empty()) return result;
  if (spec.start.mode == StartMode::kPath) result.path_remaining = draw(spec.start.path_remaining, rng);
  // 5. Milestone.
  place_milestone(sc, lot, spec.milestone, app);
  // 6. Static obstacles: the lot's walls and curbs, the parked cars, pillars.
  sc.statics.clear();
  for (const StaticBox& w : lot.walls) {
    const bool dropped = (w.kind == StaticKind::kWall && !spec.lot.walls) || (w.kind == StaticKind::kCurb && !spec.lot.curbs);
    if (!dropped) sc.statics.push_back(w);
  }
  place_parked_cars(sc, occupancy, spec.parked_cars, rng);
  const OrientedBox start_box = footprint(sc.start, vehicle);
  place_pillars(sc, spec.obstacles, sc.target.box, start_box, rng);
  // 7. Feasibility.
  result.why_not = infeasibility(sc, start_box);
  if (result.why_not.empty()) result.scenario = std::move(sc);
  return result;
}

// The traffic stage, after everything else: its own random stream, so that
// a spec without traffic draws exactly the scenarios it drew before. A
// vehicle whose track ever comes within kStartClearanceM of the car's
// start footprint is dropped (by construction none should): the car must
// be safe where it stands.
void add_traffic(Scenario& sc, const LotSpec& lot, const ScenarioSpec& spec, const ManoeuvrePath& manoeuvre_path,
                 uint64_t seed, int attempt) {
  constexpr double kStartClearanceM = 0.3;
  constexpr uint64_t kTrafficStream = 0x7aff1c;
  Rng rng = Rng::stream(seed ^ kTrafficStream, static_cast<uint64_t>(attempt));
  std::vector<TrafficDeparture> departures = draw_traffic_departures(sc, spec.traffic, spec.parked_cars, rng);
  std::vector<PlannedManoeuvre> manoeuvres;
  if (spec.traffic.parking_manoeuvres) {
    manoeuvres = draw_parking_manoeuvres(sc, spec.traffic, spec.parked_cars, manoeuvre_path, rng, &departures);
  }
  append_pedestrian_departures(sc, spec.traffic, rng, &departures);
  ScenarioTraffic traffic =
      simulate_traffic(lot, departures, {spec.traffic.horizon_s, spec.traffic.period_s}, rng.next_u64());
  join_parking_manoeuvres(manoeuvres, spec.traffic, &traffic);
  const OrientedBox start_box = footprint(sc.start, sc.vehicle);
  std::erase_if(traffic.vehicles, [&](const TrafficVehicle& v) {
    for (const Pose2& p : v.poses) {
      if (box_distance_m(start_box, {p.position(), p.heading_rad, v.length_m, v.width_m}) < kStartClearanceM) return true;
    }
    return false;
  });
  traffic.holds_for_car = spec.traffic.reactive;
  sc.traffic = std::move(traffic);
  remove_leaving_cars(sc);  // after the drops above: a car that does not leave stays parked
}

}  // namespace

ScenarioGenerator::ScenarioGenerator(ScenarioSpec spec, uint64_t occupancy_seed, ScenarioCheck check,
                                     PathStart path_start, ManoeuvrePath manoeuvre_path)
    : ScenarioGenerator(load_spec_lot(spec), ScenarioSpec(spec), occupancy_seed, std::move(check),
                        std::move(path_start), std::move(manoeuvre_path)) {}  // copy: argument order is unspecified

ScenarioGenerator::ScenarioGenerator(LotSpec lot, ScenarioSpec spec, uint64_t occupancy_seed, ScenarioCheck check,
                                     PathStart path_start, ManoeuvrePath manoeuvre_path)
    : lot_(std::move(lot)),
      spec_(std::move(spec)),
      check_(std::move(check)),
      path_start_(std::move(path_start)),
      manoeuvre_path_(std::move(manoeuvre_path)) {
  if (spec_.feasibility.require_path && !check_) {
    throw InputError(spec_.file + ": key 'feasibility.require_path' needs the planner's check, which this command does not install");
  }
  if (spec_.start.mode == StartMode::kPath && !path_start_) {
    throw_input_error(spec_.file, spec_.line_of("start.mode"),
                      "key 'start.mode': path needs the planner, which this command does not install");
  }
  if (spec_.traffic.source == TrafficSource::kSumo && spec_.traffic.parking_manoeuvres && !manoeuvre_path_) {
    throw_input_error(spec_.file, spec_.line_of("traffic.parking_manoeuvres"),
                      "key 'traffic.parking_manoeuvres': needs the planner, which this command does not install");
  }
  vehicle_ = vehicle_dims(spec_.vehicle, spec_.file, spec_.line_of("vehicle"));
  check_sensor_preset(spec_.sensor, spec_.file, spec_.line_of("sensor"));
  check_spec();
  if (spec_.occupancy.source == OccupancySource::kSumo) {
    snapshots_ = simulate_occupancy(lot_, spec_.occupancy.demand, occupancy_seed);
    if (snapshots_.empty()) throw InputError(spec_.file + ": the SUMO run gave no occupancy snapshot");
  }
}

void ScenarioGenerator::check_spec() const {
  // At the key's line in the spec (or its section's, when the key is a default).
  auto fail = [&](const char* key, const std::string& what) {
    throw_input_error(spec_.file, spec_.line_of(key), std::string("key '") + key + "': " + what);
  };
  const int n = static_cast<int>(lot_.slots.size());
  const bool forced_target = spec_.target.choice == TargetChoice::kId;
  if (forced_target && lot_.find_slot(spec_.target.id) < 0) {
    std::string some;
    for (int i = 0; i < std::min(n, 4); ++i) some += (i ? ", " : "") + lot_.slots[i].id;
    fail("target.id", "no slot '" + spec_.target.id + "' in lot '" + lot_.name + "' (slots: " + some +
                          (n > 4 ? ", ..." : "") + ")");
  }
  const OccupancySpec& occ = spec_.occupancy;
  const std::string lot_size = " (lot '" + lot_.name + "' has " + std::to_string(n) + " slots)";
  if (!forced_target && occ.source == OccupancySource::kRandom) {
    if (occ.count && occ.count->lo >= n) {
      fail("occupancy.count",
           "at least " + std::to_string(static_cast<int>(occ.count->lo)) + " parked cars leave no free slot" + lot_size);
    }
    if (!occ.count && occ.probability >= 1.0) fail("occupancy.probability", "1 leaves no free slot" + lot_size);
  }
  if (occ.source == OccupancySource::kPattern) {
    if (static_cast<int>(occ.pattern.size()) != n) {
      fail("occupancy.pattern", "has " + std::to_string(occ.pattern.size()) + " places, the lot has " +
                                    std::to_string(n) + " slots");
    }
    if (!forced_target && occ.pattern.find_first_of(".?") == std::string::npos) {
      fail("occupancy.pattern", "'" + occ.pattern + "' leaves no free slot");
    }
  }
  if (spec_.start.mode == StartMode::kMarker && !lot_.find_marker("parkrl.start")) {
    fail("start.mode", "marker needs a <poi type=\"parkrl.start\"> in " + lot_.additional_file);
  }
  if (spec_.milestone.mode == MilestoneMode::kMarker && !lot_.find_marker("parkrl.milestone")) {
    fail("milestone.mode", "marker needs a <poi type=\"parkrl.milestone\"> in " + lot_.additional_file);
  }
}

Scenario ScenarioGenerator::generate(uint64_t seed) const {
  std::string why;
  for (int attempt = 0; attempt < spec_.max_attempts; ++attempt) {
    Rng rng = Rng::stream(seed, static_cast<uint64_t>(attempt));
    Attempt a = generate_once(lot_, spec_, vehicle_, snapshots_, rng);
    if (a.scenario) {
      a.scenario->seed = seed;
      a.scenario->attempt = attempt;
      if (spec_.start.mode == StartMode::kPath) {
        const std::string no = path_start_(*a.scenario, a.path_remaining);
        if (!no.empty()) {
          why = "no path to start on (" + no + ")";
          continue;
        }
      }
      if (spec_.feasibility.require_path) {
        const std::string no = check_(*a.scenario);
        if (!no.empty()) {
          ++rejected_;
          why = "the planner finds no path (" + no + ")";
          continue;
        }
      }
      if (spec_.traffic.source == TrafficSource::kSumo) {
        add_traffic(*a.scenario, lot_, spec_, manoeuvre_path_, seed, attempt);
      }
      ++accepted_;
      return std::move(*a.scenario);
    }
    why = a.why_not;
  }
  throw InputError(spec_.file + ": no feasible scenario in " + std::to_string(spec_.max_attempts) +
                   " attempts for seed " + std::to_string(seed) + ": " + why);
}

}  // namespace parkrl
