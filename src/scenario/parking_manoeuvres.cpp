#include "parking_manoeuvres.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "range_draw.h"
#include "traffic_departures.h"

namespace parkrl {

namespace {

// A walking pace, as a driver manoeuvres in a lot, stopping at each cusp.
constexpr double kManoeuvreSpeedM_S = 1.0;
constexpr double kManoeuvreAccelM_S2 = 0.7;
// Clearance of a manoeuvre to the car's start footprint and its target slot.
constexpr double kCarClearanceM = 0.3;
// Where along a lane (m, the body centre from the space's own projection
// onto the lane, in the lane's direction) a car joins it or stops beside
// the space, in the order tried on each lane: the first with a clear path
// wins.
constexpr double kLeaveOffsetsM[] = {5.0, 3.0, 7.0, 9.0};
constexpr double kEnterOffsetsM[] = {-5.0, 5.0, -3.0, 3.0, -7.0, 7.0, 0.0};
// SUMO stops a car at its stop to the centimetre (sumo/traffic_sim.h).
constexpr double kStopToleranceM = 0.05;
// Spaces tried per scenario and kind before giving up: each try builds the
// planner for its space and tries its curves (most of the generation's time).
constexpr int kMaxTries = 6;
// A lane within this of a space's centre may be the one its car uses.
constexpr double kLaneReachM = 8.0;

// The arc length travelled after `t_s` of a run `length_m` long that starts
// and ends standing: accelerate, cruise, brake (a triangle when short).
struct RunProfile {
  double length_m, cruise_m_s, ramp_s, total_s;
  explicit RunProfile(double length) : length_m(length) {
    cruise_m_s = std::min(kManoeuvreSpeedM_S, std::sqrt(kManoeuvreAccelM_S2 * length));
    ramp_s = cruise_m_s / kManoeuvreAccelM_S2;
    const double ramp_m = 0.5 * cruise_m_s * ramp_s;
    total_s = cruise_m_s > 0.0 ? 2.0 * ramp_s + (length - 2.0 * ramp_m) / cruise_m_s : 0.0;
  }
  double at(double t_s) const {
    if (t_s <= 0.0) return 0.0;
    if (t_s >= total_s) return length_m;
    if (t_s < ramp_s) return 0.5 * kManoeuvreAccelM_S2 * t_s * t_s;
    if (t_s > total_s - ramp_s) return length_m - 0.5 * kManoeuvreAccelM_S2 * (total_s - t_s) * (total_s - t_s);
    return 0.5 * cruise_m_s * ramp_s + cruise_m_s * (t_s - ramp_s);
  }
};

Pose2 lerp_pose(const Pose2& a, const Pose2& b, double u) {
  return {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m),
          wrap_angle_rad(a.heading_rad + u * wrap_angle_rad(b.heading_rad - a.heading_rad))};
}

// The path driven from `from`, one pose every period_s after it, its end
// the last: each run of one gear from standing to standing.
std::vector<Pose2> timed_path(const Pose2& from, const std::vector<ManoeuvrePose>& path, double period_s) {
  struct Run {
    std::vector<Pose2> poses;  // its start included
    std::vector<double> s_m;
    double start_s = 0.0;
    RunProfile profile{0.0};
  };
  std::vector<Run> runs;
  Pose2 prev = from;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i == 0 || path[i].gear != path[i - 1].gear) runs.push_back({{prev}, {0.0}, 0.0, RunProfile(0.0)});
    Run& r = runs.back();
    r.s_m.push_back(r.s_m.back() + (path[i].centre.position() - prev.position()).norm());
    r.poses.push_back(path[i].centre);
    prev = path[i].centre;
  }
  double t = 0.0;
  for (Run& r : runs) {
    r.profile = RunProfile(r.s_m.back());
    r.start_s = t;
    t += r.profile.total_s;
  }
  std::vector<Pose2> out;
  if (runs.empty()) return out;
  const long steps = std::max(1L, static_cast<long>(std::ceil(t / period_s - 1e-9)));
  size_t run = 0;
  for (long k = 1; k <= steps; ++k) {
    const double time_s = std::min(t, static_cast<double>(k) * period_s);
    while (run + 1 < runs.size() && time_s > runs[run + 1].start_s) ++run;
    const Run& r = runs[run];
    const double s = r.profile.at(time_s - r.start_s);
    const size_t j = static_cast<size_t>(std::upper_bound(r.s_m.begin(), r.s_m.end(), s) - r.s_m.begin());
    if (j >= r.s_m.size()) {
      out.push_back(r.poses.back());
      continue;
    }
    const double span = r.s_m[j] - r.s_m[j - 1];
    out.push_back(lerp_pose(r.poses[j - 1], r.poses[j], span > 0.0 ? (s - r.s_m[j - 1]) / span : 1.0));
  }
  out.back() = runs.back().poses.back();
  return out;
}

const ScenarioLane* lane_of(const Scenario& sc, const ScenarioSlot& slot) {
  for (const ScenarioLane& lane : sc.lanes) {
    if (lane.id == slot.lane_id) return &lane;
  }
  return nullptr;
}

// The body-centre pose on the lane `offset_m` along it from the space's
// projection (and its arc length), when a car length_m long fits there: its
// rear at least rear_min_m along the lane and its front at least
// kRoomAheadM before the lane's end (SUMO ends the route of a car that
// departs at its end at once).
std::optional<std::pair<Pose2, double>> lane_pose(const ScenarioLane& lane, const ScenarioSlot& slot, double offset_m,
                                                  double length_m, double rear_min_m) {
  constexpr double kRoomAheadM = 3.0;
  const double s = polyline_project(lane.shape_m, slot.box.centre_m).s_m + offset_m;
  if (s - 0.5 * length_m < rear_min_m || s + 0.5 * length_m + kRoomAheadM > polyline_length_m(lane.shape_m)) {
    return std::nullopt;
  }
  const Vec2 p = polyline_point_at(lane.shape_m, s);
  const Vec2 dir = polyline_dir_at(lane.shape_m, s);
  return std::make_pair(Pose2{p.x(), p.y(), std::atan2(dir.y(), dir.x())}, s);
}

// Clear of the car where it starts and of the slot it parks in.
bool clear_of_car(const Scenario& sc, const std::vector<Pose2>& path, double length_m, double width_m) {
  const OrientedBox start{sc.start.position(), sc.start.heading_rad, sc.vehicle.length_m, sc.vehicle.width_m};
  for (const Pose2& p : path) {
    const OrientedBox box{p.position(), p.heading_rad, length_m, width_m};
    if (box_distance_m(box, start) < kCarClearanceM || box_distance_m(box, sc.target.box) < kCarClearanceM) return false;
  }
  return true;
}

// The index of the first pose `track` holds within kStopToleranceM of `at`.
std::optional<size_t> first_pose_at(const std::vector<Pose2>& track, const Pose2& at) {
  for (size_t j = 0; j < track.size(); ++j) {
    if ((track[j].position() - at.position()).norm() < kStopToleranceM) return j;
  }
  return std::nullopt;
}

TrafficVehicle* find_vehicle(ScenarioTraffic* traffic, size_t departure) {
  const std::string id = "traffic" + std::to_string(departure);
  for (TrafficVehicle& v : traffic->vehicles) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

struct Placed {
  PlannedManoeuvre manoeuvre;
  TrafficDeparture departure;
};

// A lane a manoeuvre may join or leave, with the least arc length its rear
// may have on it.
struct LaneChoice {
  const ScenarioLane* lane;
  double rear_min_m;
};

// Where a car joins or leaves the lane: each of `lanes` at each of
// `offsets_m` where a car length_m long fits (lane_pose), as the query's
// lane poses, with their lanes and arc lengths.
template <size_t N>
void lane_poses(const std::vector<LaneChoice>& lanes, const ScenarioSlot& slot, const double (&offsets_m)[N],
                double length_m, ManoeuvreQuery* q, std::vector<std::pair<const ScenarioLane*, double>>* on) {
  for (const LaneChoice& c : lanes) {
    for (const double offset_m : offsets_m) {
      if (const auto p = lane_pose(*c.lane, slot, offset_m, length_m, c.rear_min_m)) {
        q->lane_poses.push_back(p->first);
        on->push_back({c.lane, p->second});
      }
    }
  }
}

// An entering path driven backwards in time: its poses in reverse order,
// each reached in the other gear, from `parked` (creeping along the car's
// axis to where the path ends, when the planner ended it off the parked
// pose) to the lane pose it started from.
std::vector<ManoeuvrePose> reversed(const std::vector<ManoeuvrePose>& in, const Pose2& lane, const Pose2& parked) {
  std::vector<ManoeuvrePose> out;
  const Pose2& end = in.back().centre;
  const Vec2 creep = end.position() - parked.position();
  const int steps = static_cast<int>(std::ceil(creep.norm() / 0.05));
  const int creep_gear = creep.dot(heading_dir(parked.heading_rad)) >= 0.0 ? 1 : -1;
  for (int k = 1; k <= steps; ++k) out.push_back({lerp_pose(parked, end, static_cast<double>(k) / steps), creep_gear});
  for (size_t k = in.size() - 1; k-- > 0;) out.push_back({in[k].centre, -in[k + 1].gear});
  out.push_back({lane, -in.front().gear});
  return out;
}

// The car parked in `slot` pulls out at leave_s onto one of `lanes`.
std::optional<Placed> plan_leaving(const Scenario& sc, const ScenarioSlot& slot, const std::vector<LaneChoice>& lanes,
                                   double leave_s, double speed_m_s, double period_s, const ManoeuvrePath& find_path) {
  Scenario without = sc;  // the statics without its own parked car
  const auto car = std::find_if(without.statics.begin(), without.statics.end(),
                                [&](const StaticBox& s) { return s.id == parked_car_id(slot.id); });
  if (car == without.statics.end()) return std::nullopt;
  const OrientedBox box = car->box;
  without.statics.erase(car);
  const Pose2 parked{box.centre_m.x(), box.centre_m.y(), box.heading_rad};
  // Its way in, from the lane to where it stands, is its way out backwards.
  ManoeuvreQuery q{box.length_m, box.width_m, {box.centre_m, box.heading_rad, slot.box.length_m, slot.box.width_m},
                   {box.heading_rad}, {}};
  std::vector<std::pair<const ScenarioLane*, double>> on;
  lane_poses(lanes, slot, kLeaveOffsetsM, box.length_m, &q, &on);
  const ManoeuvreFound found = find_path(without, q);
  if (found.lane_pose < 0 || found.path.empty()) return std::nullopt;
  const Pose2& joins = q.lane_poses[static_cast<size_t>(found.lane_pose)];
  const auto [lane, s_m] = on[static_cast<size_t>(found.lane_pose)];
  std::vector<Pose2> timed = timed_path(parked, reversed(found.path, joins, parked), period_s);
  if (!clear_of_car(sc, timed, box.length_m, box.width_m)) return std::nullopt;
  TrafficDeparture d;
  d.edge_id = lane->edge_id;
  d.length_m = box.length_m;
  d.width_m = box.width_m;
  d.max_speed_m_s = speed_m_s;
  d.depart_s = leave_s + period_s * static_cast<double>(timed.size() + 1);  // a period after the path's end
  d.depart_pos_m = to_sumo_pos_m(*lane, s_m + 0.5 * box.length_m);
  d.depart_standing = true;
  return Placed{{TrafficManoeuvre::kLeave, 0, slot.id, parked, joins, leave_s, std::move(timed)}, d};
}

// A car of length_m x width_m enters one of `lanes` at its start at
// depart_s, stops beside `slot` and drives in, nose first or backing in.
std::optional<Placed> plan_entering(const Scenario& sc, const ScenarioSlot& slot, const std::vector<LaneChoice>& lanes,
                                    double length_m, double width_m, double depart_s, double speed_m_s,
                                    double period_s, const ManoeuvrePath& find_path) {
  ManoeuvreQuery q{length_m, width_m, slot.box, {slot.box.heading_rad, wrap_angle_rad(slot.box.heading_rad + M_PI)}, {}};
  std::vector<std::pair<const ScenarioLane*, double>> on;
  lane_poses(lanes, slot, kEnterOffsetsM, length_m, &q, &on);
  const ManoeuvreFound found = find_path(sc, q);
  if (found.lane_pose < 0 || found.path.empty()) return std::nullopt;
  const Pose2& stops = q.lane_poses[static_cast<size_t>(found.lane_pose)];
  const auto [lane, s_m] = on[static_cast<size_t>(found.lane_pose)];
  std::vector<Pose2> timed = timed_path(stops, found.path, period_s);
  if (!clear_of_car(sc, timed, length_m, width_m)) return std::nullopt;
  TrafficDeparture d;
  d.edge_id = lane->edge_id;
  d.length_m = length_m;
  d.width_m = width_m;
  d.max_speed_m_s = speed_m_s;
  d.depart_s = depart_s;
  d.depart_pos_m = to_sumo_pos_m(*lane, length_m);  // fully on the lane at its start
  d.stop_pos_m = to_sumo_pos_m(*lane, s_m + 0.5 * length_m);
  // SUMO holds it at the stop while it turns in, so that its followers wait.
  d.stop_s = period_s * static_cast<double>(timed.size() + 1);
  return Placed{{TrafficManoeuvre::kEnter, 0, slot.id, found.path.back().centre, stops, 0.0, std::move(timed)}, d};
}

}  // namespace

std::vector<PlannedManoeuvre> draw_parking_manoeuvres(const Scenario& sc, const TrafficSpec& spec,
                                                      const ParkedCarSpec& cars, const ManoeuvrePath& find_path,
                                                      Rng& rng, std::vector<TrafficDeparture>* departures) {
  std::vector<PlannedManoeuvre> out;
  const ScenarioLane* own = start_lane(sc);
  const double car_front_s_m =
      own ? polyline_project(own->shape_m, sc.start.position()).s_m + 0.5 * sc.vehicle.length_m : 0.0;
  // The lanes a car in `slot` may use: those within kLaneReachM of it, the
  // slot's own first. A leaving car joins one (`joining`): in the car's own
  // lane only ahead of the car, driving away (SUMO's cars do not see the
  // car). An entering car comes along one: not the car's own lane (it
  // would come from behind the car), and one that starts away from the car
  // (for the longest car drawn).
  auto lanes_for = [&](const ScenarioSlot& slot, bool joining) {
    std::vector<LaneChoice> out;
    const ScenarioLane* mine = lane_of(sc, slot);
    for (const ScenarioLane& lane : sc.lanes) {
      if (polyline_project(lane.shape_m, slot.box.centre_m).distance_m > kLaneReachM) continue;
      if (!joining && (&lane == own || !enters_clear_of_car(sc, lane, cars.length_m.hi, spec.entry_clearance_m))) {
        continue;
      }
      // An entering car stops with room behind it for where it entered.
      const double rear_min_m =
          joining ? (&lane == own ? car_front_s_m + spec.ahead_gap_m : 0.0) : cars.length_m.hi + 1.0;
      const LaneChoice c{&lane, rear_min_m};
      if (&lane == mine) {
        out.insert(out.begin(), c);
      } else {
        out.push_back(c);
      }
    }
    return out;
  };
  std::vector<int> parked, free;  // by slot index, in the lot's order
  for (int i = 0; i < static_cast<int>(sc.slots.size()); ++i) {
    if (i == sc.target.slot) continue;
    (sc.slots[i].occupied ? parked : free).push_back(i);
  }
  auto take = [&](std::vector<int>& from) -> const ScenarioSlot& {
    const size_t k = rng.uniform_index(from.size());
    const int slot = from[k];
    from.erase(from.begin() + static_cast<std::ptrdiff_t>(k));
    return sc.slots[static_cast<size_t>(slot)];
  };
  auto keep = [&](Placed&& p) {
    p.manoeuvre.departure = departures->size();
    departures->push_back(p.departure);
    out.push_back(std::move(p.manoeuvre));
  };
  const int leaving = static_cast<int>(std::lround(draw(spec.leaving, rng)));
  for (int tries = 0, left = 0; left < leaving && tries < kMaxTries && !parked.empty(); ++tries) {
    const ScenarioSlot& slot = take(parked);
    const double leave_s = spec.period_s * std::round(draw(spec.departures_s, rng) / spec.period_s);
    const double speed_m_s = draw(spec.speed_m_s, rng);
    if (auto p = plan_leaving(sc, slot, lanes_for(slot, true), leave_s, speed_m_s, spec.period_s, find_path)) {
      keep(std::move(*p));
      ++left;
    }
  }
  const int entering = static_cast<int>(std::lround(draw(spec.entering, rng)));
  for (int tries = 0, entered = 0; entered < entering && tries < kMaxTries && !free.empty(); ++tries) {
    const ScenarioSlot& slot = take(free);
    const double length_m = draw(cars.length_m, rng), width_m = draw(cars.width_m, rng);
    const double depart_s = draw(spec.departures_s, rng), speed_m_s = draw(spec.speed_m_s, rng);
    if (auto p = plan_entering(sc, slot, lanes_for(slot, false), length_m, width_m, depart_s, speed_m_s,
                               spec.period_s, find_path)) {
      keep(std::move(*p));
      ++entered;
    }
  }
  return out;
}

void join_parking_manoeuvres(const std::vector<PlannedManoeuvre>& manoeuvres, const TrafficSpec& spec,
                             ScenarioTraffic* traffic) {
  const double period_s = traffic->period_s;
  std::vector<std::string> dropped;
  for (const PlannedManoeuvre& m : manoeuvres) {
    TrafficVehicle* v = find_vehicle(traffic, m.departure);
    if (!v) continue;  // not inserted: a leaving car stays parked, an entering one never came
    const double path_s = period_s * static_cast<double>(m.path.size());
    if (m.kind == TrafficManoeuvre::kLeave) {
      // SUMO's track starts where the path ends, one period after it.
      const double expected_s = m.leave_s + path_s + period_s;
      if (std::abs(v->start_s - expected_s) > 0.5 * period_s || v->poses.empty() ||
          (v->poses.front().position() - m.lane_pose.position()).norm() > kStopToleranceM) {
        dropped.push_back(v->id);
        continue;
      }
      const long stand = std::lround(m.leave_s / period_s) + 1;
      std::vector<Pose2> poses(static_cast<size_t>(stand), m.space_pose);
      poses.insert(poses.end(), m.path.begin(), m.path.end());
      poses.insert(poses.end(), v->poses.begin(), v->poses.end());
      v->poses = std::move(poses);
      v->start_s = 0.0;
      v->manoeuvre_start_s = m.leave_s;
      v->manoeuvre_end_s = m.leave_s + path_s;
    } else {
      const std::optional<size_t> stop = first_pose_at(v->poses, m.lane_pose);
      if (!stop) {
        dropped.push_back(v->id);
        continue;
      }
      v->poses.resize(*stop + 1);
      v->poses.insert(v->poses.end(), m.path.begin(), m.path.end());
      v->manoeuvre_start_s = v->start_s + period_s * static_cast<double>(*stop);
      v->manoeuvre_end_s = v->manoeuvre_start_s + path_s;
      // It stands in the space to the end of the recording.
      const long last = std::lround((spec.horizon_s - v->start_s) / period_s);
      if (static_cast<long>(v->poses.size()) <= last) v->poses.resize(static_cast<size_t>(last + 1), m.space_pose);
    }
    v->manoeuvre = m.kind;
    v->slot_id = m.slot_id;
  }
  std::erase_if(traffic->vehicles, [&](const TrafficVehicle& v) {
    return std::find(dropped.begin(), dropped.end(), v.id) != dropped.end();
  });
}

void remove_leaving_cars(Scenario& sc) {
  for (const TrafficVehicle& v : sc.traffic.vehicles) {
    if (v.manoeuvre != TrafficManoeuvre::kLeave) continue;
    std::erase_if(sc.statics, [&](const StaticBox& s) { return s.id == parked_car_id(v.slot_id); });
  }
}

}  // namespace parkrl
