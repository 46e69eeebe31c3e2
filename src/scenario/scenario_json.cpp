#include "scenario/scenario_json.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "core/error.h"
#include "core/json_text.h"
#include "sumo/input_limits.h"

namespace parkrl {

using Json = nlohmann::ordered_json;

namespace {

Json vec(const Vec2& v) { return Json::array({v.x(), v.y()}); }
// Every length and position within the readers' bound (sumo/input_limits.h):
// a scenario JSON is input too, and a huge one would size images and grids.
double number(const Json& j) {
  const double v = j.get<double>();
  if (!(std::abs(v) <= sumo_limits::kMaxCoordinateM)) {
    throw std::invalid_argument("the number " + j.dump() + " is beyond the bound of 100000 (docs/input_limits.md)");
  }
  return v;
}
Vec2 vec(const Json& j) { return {number(j.at(0)), number(j.at(1))}; }

Json box(const OrientedBox& b) {
  return {{"centre_m", vec(b.centre_m)}, {"heading_rad", b.heading_rad}, {"length_m", b.length_m}, {"width_m", b.width_m}};
}
OrientedBox box(const Json& j) {
  const OrientedBox b{vec(j.at("centre_m")), number(j.at("heading_rad")), number(j.at("length_m")), number(j.at("width_m"))};
  if (!(b.length_m > 0.0 && b.width_m > 0.0)) {
    throw std::invalid_argument("a box of " + j.at("length_m").dump() + " x " + j.at("width_m").dump() +
                                " m: sizes must be > 0");
  }
  return b;
}

ParkingDirection direction_from(const std::string& s) {
  for (ParkingDirection d : {ParkingDirection::kForward, ParkingDirection::kReverse, ParkingDirection::kEither}) {
    if (s == to_string(d)) return d;
  }
  throw std::invalid_argument("unknown direction '" + s + "'");
}

StaticKind kind_from(const std::string& s) {
  for (StaticKind k : {StaticKind::kWall, StaticKind::kCurb, StaticKind::kPillar, StaticKind::kParkedCar}) {
    if (s == to_string(k)) return k;
  }
  throw std::invalid_argument("unknown static kind '" + s + "'");
}

// A track is [[x_m, y_m, heading_rad], ...], one pose per period.
Json traffic_json(const ScenarioTraffic& traffic) {
  Json vehicles = Json::array();
  for (const TrafficVehicle& v : traffic.vehicles) {
    Json poses = Json::array();
    for (const Pose2& p : v.poses) poses.push_back(Json::array({p.x_m, p.y_m, p.heading_rad}));
    Json jv = {{"id", v.id}, {"length_m", v.length_m}, {"width_m", v.width_m}, {"edge_id", v.edge_id},
               {"depart_s", v.depart_s}, {"depart_pos_m", v.depart_pos_m}, {"max_speed_m_s", v.max_speed_m_s},
               {"start_s", v.start_s}, {"poses", poses}};
    if (v.pedestrian) jv["walk"] = {{"to_pos_m", v.walk_to_pos_m}};  // absent for a vehicle
    if (v.depart_standing) jv["depart_standing"] = true;  // these three absent for a vehicle that only drives a lane
    if (v.stop_pos_m >= 0.0) jv["stop"] = {{"pos_m", v.stop_pos_m}, {"duration_s", v.stop_s}};
    if (v.manoeuvre != TrafficManoeuvre::kNone) {
      jv["manoeuvre"] = {{"kind", to_string(v.manoeuvre)}, {"slot_id", v.slot_id},
                         {"start_s", v.manoeuvre_start_s}, {"end_s", v.manoeuvre_end_s}};
    }
    vehicles.push_back(std::move(jv));
  }
  Json j = {{"period_s", traffic.period_s}};
  if (traffic.holds_for_car) j["holds_for_car"] = true;  // absent for a pure replay
  j["vehicles"] = vehicles;
  return j;
}

// Within the spec reader's bounds (docs/input_limits.md): the same limits
// hold for a scenario file as for the spec that made it.
ScenarioTraffic traffic_from(const Json& j) {
  constexpr double kMinPeriodS = 0.02;
  constexpr size_t kMaxPoses = 200'000;
  ScenarioTraffic traffic;
  traffic.period_s = number(j.at("period_s"));
  if (!(traffic.period_s >= kMinPeriodS && traffic.period_s <= 1.0)) {
    throw std::invalid_argument("traffic.period_s " + j.at("period_s").dump() + " is outside [0.02, 1]");
  }
  traffic.holds_for_car = j.value("holds_for_car", false);
  size_t poses = 0;
  for (const Json& v : j.at("vehicles")) {
    TrafficVehicle t;
    t.id = v.at("id").get<std::string>();
    t.length_m = number(v.at("length_m"));
    t.width_m = number(v.at("width_m"));
    t.edge_id = v.at("edge_id").get<std::string>();
    t.depart_s = number(v.at("depart_s"));
    t.depart_pos_m = number(v.at("depart_pos_m"));
    t.max_speed_m_s = number(v.at("max_speed_m_s"));
    t.start_s = number(v.at("start_s"));
    t.depart_standing = v.value("depart_standing", false);
    if (v.contains("walk")) {
      t.pedestrian = true;
      t.walk_to_pos_m = number(v.at("walk").at("to_pos_m"));
      if (!(t.walk_to_pos_m >= 0.0)) throw std::invalid_argument("traffic pedestrian '" + t.id + "': walk.to_pos_m must be >= 0");
    }
    if (v.contains("stop")) {
      t.stop_pos_m = number(v.at("stop").at("pos_m"));
      t.stop_s = number(v.at("stop").at("duration_s"));
      if (!(t.stop_pos_m >= 0.0 && t.stop_s >= 0.0)) {
        throw std::invalid_argument("traffic vehicle '" + t.id + "': a stop's pos_m and duration_s must be >= 0");
      }
    }
    if (v.contains("manoeuvre")) {
      const Json& m = v.at("manoeuvre");
      const std::string kind = m.at("kind").get<std::string>();
      if (kind == to_string(TrafficManoeuvre::kLeave)) {
        t.manoeuvre = TrafficManoeuvre::kLeave;
      } else if (kind == to_string(TrafficManoeuvre::kEnter)) {
        t.manoeuvre = TrafficManoeuvre::kEnter;
      } else {
        throw std::invalid_argument("traffic vehicle '" + t.id + "': unknown manoeuvre '" + kind + "' (leave, enter)");
      }
      t.slot_id = m.at("slot_id").get<std::string>();
      t.manoeuvre_start_s = number(m.at("start_s"));
      t.manoeuvre_end_s = number(m.at("end_s"));
    }
    if (!(t.length_m > 0.0 && t.width_m > 0.0)) throw std::invalid_argument("traffic vehicle '" + t.id + "' has a size <= 0");
    poses += v.at("poses").size();
    if (poses > kMaxPoses) throw std::invalid_argument("traffic holds more than 200000 poses (docs/input_limits.md)");
    for (const Json& p : v.at("poses")) {
      if (p.size() != 3) throw std::invalid_argument("a traffic pose must be [x_m, y_m, heading_rad], found " + p.dump());
      t.poses.push_back({number(p.at(0)), number(p.at(1)), number(p.at(2))});
    }
    traffic.vehicles.push_back(std::move(t));
  }
  return traffic;
}

}  // namespace

std::string scenario_to_json(const Scenario& sc) {
  Json j;
  j["format"] = "parkrl.scenario.v1";
  j["spec_name"] = sc.spec_name;
  j["lot_name"] = sc.lot_name;
  j["net_file"] = sc.net_file;
  j["seed"] = sc.seed;
  j["attempt"] = sc.attempt;
  j["bounds"] = {{"min_m", vec(sc.bounds.min_m)}, {"max_m", vec(sc.bounds.max_m)}};
  j["vehicle"] = {{"preset", sc.vehicle.preset}, {"length_m", sc.vehicle.length_m}, {"width_m", sc.vehicle.width_m}};
  j["sensor"] = sc.sensor;
  j["direction"] = to_string(sc.direction);
  j["start"] = {{"x_m", sc.start.x_m}, {"y_m", sc.start.y_m}, {"heading_rad", sc.start.heading_rad}};
  j["target"] = {{"slot", sc.target.slot},
                 {"box", box(sc.target.box)},
                 {"goal_headings_rad", sc.target.goal_headings_rad},
                 {"aisle_end_m", vec(sc.target.aisle_end_m)}};
  j["milestone"] = {{"point_m", vec(sc.milestone_m)}, {"radius_m", sc.milestone_radius_m}};
  Json lanes = Json::array();
  for (const ScenarioLane& l : sc.lanes) {
    Json shape = Json::array();
    for (const Vec2& p : l.shape_m) shape.push_back(vec(p));
    lanes.push_back({{"id", l.id}, {"edge_id", l.edge_id}, {"width_m", l.width_m}, {"length_m", l.length_m}, {"shape_m", shape}});
  }
  j["lanes"] = lanes;
  Json slots = Json::array();
  for (const ScenarioSlot& s : sc.slots) {
    slots.push_back({{"id", s.id}, {"area_id", s.area_id}, {"lane_id", s.lane_id}, {"box", box(s.box)}, {"occupied", s.occupied}});
  }
  j["slots"] = slots;
  Json statics = Json::array();
  for (const StaticBox& s : sc.statics) statics.push_back({{"id", s.id}, {"kind", to_string(s.kind)}, {"box", box(s.box)}});
  j["statics"] = statics;
  if (!sc.traffic.empty()) j["traffic"] = traffic_json(sc.traffic);  // absent for a static lot
  return j.dump(1) + "\n";
}

Scenario scenario_from_json(const std::string& text, const std::string& file) {
  const Json j = parse_json_text<Json>(text, file);
  try {
    if (j.at("format").get<std::string>() != "parkrl.scenario.v1") {
      throw InputError(file + ": not a parkrl scenario (format '" + j.at("format").get<std::string>() + "')");
    }
    Scenario sc;
    sc.spec_name = j.at("spec_name").get<std::string>();
    sc.lot_name = j.at("lot_name").get<std::string>();
    sc.net_file = j.at("net_file").get<std::string>();
    sc.seed = integer_at<uint64_t>(j, "seed", file);
    sc.attempt = integer_at<int>(j, "attempt", file);
    sc.bounds = {vec(j.at("bounds").at("min_m")), vec(j.at("bounds").at("max_m"))};
    const Vec2 extent = sc.bounds.max_m - sc.bounds.min_m;
    if (!(extent.x() >= 0.0 && extent.y() >= 0.0 && extent.x() <= sumo_limits::kMaxLotExtentM &&
          extent.y() <= sumo_limits::kMaxLotExtentM)) {
      throw InputError(file + ": the bounds span " + std::to_string(extent.x()) + " x " + std::to_string(extent.y()) +
                       " m, beyond the bound of 500 m a side (docs/input_limits.md)");
    }
    const Json& v = j.at("vehicle");
    sc.vehicle = {v.at("preset").get<std::string>(), number(v.at("length_m")), number(v.at("width_m"))};
    sc.sensor = j.at("sensor").get<std::string>();
    sc.direction = direction_from(j.at("direction").get<std::string>());
    const Json& st = j.at("start");
    sc.start = {number(st.at("x_m")), number(st.at("y_m")), number(st.at("heading_rad"))};
    const Json& t = j.at("target");
    sc.target.slot = integer_at<int>(t, "slot", file);
    sc.target.box = box(t.at("box"));
    sc.target.goal_headings_rad = t.at("goal_headings_rad").get<std::vector<double>>();
    sc.target.aisle_end_m = vec(t.at("aisle_end_m"));
    sc.milestone_m = vec(j.at("milestone").at("point_m"));
    sc.milestone_radius_m = number(j.at("milestone").at("radius_m"));
    for (const Json& l : j.at("lanes")) {
      ScenarioLane lane{l.at("id").get<std::string>(), l.at("edge_id").get<std::string>(), number(l.at("width_m")),
                        number(l.at("length_m")), {}};
      for (const Json& p : l.at("shape_m")) lane.shape_m.push_back(vec(p));
      sc.lanes.push_back(std::move(lane));
    }
    for (const Json& s : j.at("slots")) {
      sc.slots.push_back({s.at("id").get<std::string>(), s.at("area_id").get<std::string>(),
                          s.at("lane_id").get<std::string>(), box(s.at("box")), s.at("occupied").get<bool>()});
    }
    for (const Json& s : j.at("statics")) {
      sc.statics.push_back({s.at("id").get<std::string>(), kind_from(s.at("kind").get<std::string>()), box(s.at("box"))});
    }
    if (j.contains("traffic")) sc.traffic = traffic_from(j.at("traffic"));
    if (sc.target.slot < 0 || sc.target.slot >= static_cast<int>(sc.slots.size())) {
      throw InputError(file + ": target.slot " + std::to_string(sc.target.slot) + " is not a slot index");
    }
    return sc;
  } catch (const InputError&) {
    throw;
  } catch (const nlohmann::json::exception& e) {
    throw_json_error(file, text, "bad scenario", e);
  } catch (const std::exception& e) {
    throw InputError(file + ": bad scenario: " + e.what());
  }
}

}  // namespace parkrl
