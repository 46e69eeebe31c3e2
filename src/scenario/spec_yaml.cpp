#include "scenario/spec_yaml.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <set>

#include "core/error.h"
#include "core/text_file.h"
#include "scenario/yaml_reader.h"

#include "spec_limits.h"

namespace parkrl {

const char* to_string(OccupancySource v) {
  switch (v) {
    case OccupancySource::kNone: return "none";
    case OccupancySource::kRandom: return "random";
    case OccupancySource::kPattern: return "pattern";
    case OccupancySource::kSumo: return "sumo";
  }
  return "?";
}
const char* to_string(TargetChoice v) {
  switch (v) {
    case TargetChoice::kAnyFree: return "any_free";
    case TargetChoice::kNearest: return "nearest";
    case TargetChoice::kId: return "id";
  }
  return "?";
}
const char* to_string(StartMode v) {
  switch (v) {
    case StartMode::kLane: return "lane";
    case StartMode::kFixed: return "fixed";
    case StartMode::kMarker: return "marker";
    case StartMode::kSlot: return "slot";
    case StartMode::kPath: return "path";
  }
  return "?";
}
const char* to_string(MilestoneMode v) {
  switch (v) {
    case MilestoneMode::kAuto: return "auto";
    case MilestoneMode::kMarker: return "marker";
    case MilestoneMode::kFixed: return "fixed";
  }
  return "?";
}
const char* to_string(TrafficSource v) {
  switch (v) {
    case TrafficSource::kNone: return "none";
    case TrafficSource::kSumo: return "sumo";
  }
  return "?";
}
const char* to_string(ParkingDirection v) {
  switch (v) {
    case ParkingDirection::kForward: return "forward";
    case ParkingDirection::kReverse: return "reverse";
    case ParkingDirection::kEither: return "either";
  }
  return "?";
}

namespace {

namespace lim = spec_limits;

void read_demand(MapReader& d, SumoDemand& demand) {
  d.number("arrival_rate_per_h", demand.arrival_rate_per_h);
  d.number("duration_mean_s", demand.duration_mean_s);
  d.number("duration_std_s", demand.duration_std_s);
  d.number("min_duration_s", demand.min_duration_s);
  d.number("warmup_s", demand.warmup_s);
  d.number("snapshot_interval_s", demand.snapshot_interval_s);
  d.integer("snapshots", demand.snapshots);
  check(demand.arrival_rate_per_h > 0.0 && demand.arrival_rate_per_h <= 3600.0, d, "arrival_rate_per_h",
        "must be in (0, 3600]");
  check(demand.snapshots >= 1, d, "snapshots", "must be >= 1");
  check(demand.snapshot_interval_s >= 1.0, d, "snapshot_interval_s", "must be >= 1");
  if (d.has("vehicle_types")) {
    const YAML::Node list = d.take("vehicle_types");
    if (!list.IsSequence() || list.size() == 0) d.fail(list, "vehicle_types", "must be a non-empty list");
    demand.vehicle_types.clear();
    for (size_t i = 0; i < list.size(); ++i) {
      MapReader t(list[i], d.file(), "occupancy.demand.vehicle_types[" + std::to_string(i) + "]");
      VehicleTypeSpec type;
      t.text("id", type.id);
      t.number("length_m", type.length_m);
      t.number("width_m", type.width_m);
      t.number("probability", type.probability);
      check(type.length_m > 0.0 && type.width_m > 0.0, t, "length_m", "sizes must be > 0");
      check_within(t, "length_m", type.length_m, 0.0, lim::kMaxVehicleLengthM);
      check_within(t, "width_m", type.width_m, 0.0, lim::kMaxVehicleWidthM);
      check(type.probability > 0.0, t, "probability", "must be > 0");
      t.finish();
      demand.vehicle_types.push_back(type);
    }
  }
}

// "a.b" -> line for every mapping key under `node`.
void record_key_lines(const YAML::Node& node, const std::string& prefix, std::map<std::string, int>* lines) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    lines->emplace(key, kv.first.Mark().line + 1);
    record_key_lines(kv.second, key, lines);
  }
}

}  // namespace

namespace {

// A list of exactly n finite numbers; `shape` names them in the message
// (each element is checked as a number, so "[1, x, 0]" names 'x').
std::vector<double> number_list(MapReader& m, const std::string& key, size_t n, const std::string& shape) {
  const YAML::Node p = m.node()[key];
  if (!p.IsSequence() || p.size() != n) m.fail(p, key, "must be " + shape);
  std::vector<double> v;
  m.numbers(key, v);
  return v;
}

// Slot sizes and their offset from the aisle.
void read_slots(MapReader& m, SlotVariation& out) {
  m.range("width_m", out.width_m);
  m.range("length_m", out.length_m);
  m.range("aisle_offset_m", out.aisle_offset_m);
  check(!out.width_m || out.width_m->lo > 0.0, m, "width_m", "must be > 0");
  check(!out.length_m || out.length_m->lo > 0.0, m, "length_m", "must be > 0");
  if (out.width_m) check_within(m, "width_m", *out.width_m, 0.0, lim::kMaxSlotWidthM);
  if (out.length_m) check_within(m, "length_m", *out.length_m, 0.0, lim::kMaxSlotLengthM);
  check_within(m, "aisle_offset_m", out.aisle_offset_m, -lim::kMaxJitterM, lim::kMaxJitterM);
}

// Which slots are taken, and how.
void read_occupancy(MapReader& m, OccupancySpec& out) {
  m.choice("source", out.source,
           {OccupancySource::kNone, OccupancySource::kRandom, OccupancySource::kPattern, OccupancySource::kSumo});
  m.number("probability", out.probability);
  m.range("count", out.count);
  m.text("pattern", out.pattern);
  m.map("demand", [&](MapReader& d) { read_demand(d, out.demand); });
  check(out.probability >= 0.0 && out.probability <= 1.0, m, "probability", "must be in [0, 1]");
  check(!out.count || out.count->lo >= 0.0, m, "count", "must be >= 0");
  if (out.count) check_within(m, "count", *out.count, 0.0, sumo_limits::kMaxSlotsPerLot);
  check(out.pattern.find_first_not_of("X.?") == std::string::npos, m, "pattern",
        "may only hold 'X' (occupied), '.' (free) and '?' (random)");
  check(out.source != OccupancySource::kPattern || !out.pattern.empty(), m, "pattern",
        "is needed when source is pattern");
}

// The parked cars' sizes and how they stand in their slots.
void read_parked_cars(MapReader& m, ParkedCarSpec& out) {
  m.range("length_m", out.length_m);
  m.range("width_m", out.width_m);
  m.number("lateral_jitter_m", out.lateral_jitter_m);
  m.number("longitudinal_jitter_m", out.longitudinal_jitter_m);
  m.number("heading_jitter_deg", out.heading_jitter_deg);
  m.number("flip_probability", out.flip_probability);
  check(out.length_m.lo > 0.0 && out.width_m.lo > 0.0, m, "length_m", "sizes must be > 0");
  check(out.flip_probability >= 0.0 && out.flip_probability <= 1.0, m, "flip_probability", "must be in [0, 1]");
  check_within(m, "length_m", out.length_m, 0.0, lim::kMaxVehicleLengthM);
  check_within(m, "width_m", out.width_m, 0.0, lim::kMaxVehicleWidthM);
  check_within(m, "lateral_jitter_m", out.lateral_jitter_m, 0.0, lim::kMaxJitterM);
  check_within(m, "longitudinal_jitter_m", out.longitudinal_jitter_m, 0.0, lim::kMaxJitterM);
  check_within(m, "heading_jitter_deg", out.heading_jitter_deg, 0.0, lim::kMaxHeadingDeg);
}

// Loose obstacles in the lot.
void read_obstacles(MapReader& m, ObstacleSpec& out) {
  m.range("count", out.count);
  m.range("size_m", out.size_m);
  check(out.count.lo >= 0.0, m, "count", "must be >= 0");
  check(out.size_m.lo > 0.0, m, "size_m", "must be > 0");
  check_within(m, "count", out.count, 0.0, lim::kMaxObstacles);
  check_within(m, "size_m", out.size_m, 0.0, lim::kMaxObstacleSizeM);
}

// Which free slot the car parks in.
void read_target(MapReader& m, TargetSpec& out) {
  m.choice("choose", out.choice, {TargetChoice::kAnyFree, TargetChoice::kNearest, TargetChoice::kId});
  m.text("id", out.id);
  check(out.choice != TargetChoice::kId || !out.id.empty(), m, "id", "is needed when choose is id");
}

// Where the car starts.
void read_start(MapReader& m, StartSpec& out) {
  m.choice("mode", out.mode, {StartMode::kLane, StartMode::kFixed, StartMode::kMarker, StartMode::kSlot, StartMode::kPath});
  m.range("distance_m", out.distance_m);
  m.range("path_remaining", out.path_remaining);
  check_within(m, "path_remaining", out.path_remaining, 0.0, 1.0);
  m.range("lateral_m", out.lateral_m);
  if (m.has("pose")) {
    const std::vector<double> v = number_list(m, "pose", 3, "[x_m, y_m, heading_deg]");
    for (int i = 0; i < 2; ++i) check_within(m, "pose", v[i], -lim::kMaxCoordinateM, lim::kMaxCoordinateM);
    check_within(m, "pose", v[2], -360.0, 360.0);
    out.pose = {v[0], v[1], deg_to_rad(v[2])};
  }
  m.number("position_noise_m", out.position_noise_m);
  m.number("heading_noise_deg", out.heading_noise_deg);
  check_within(m, "distance_m", out.distance_m, -lim::kMaxDistanceM, lim::kMaxDistanceM);
  check_within(m, "lateral_m", out.lateral_m, -lim::kMaxDistanceM, lim::kMaxDistanceM);
  check_within(m, "position_noise_m", out.position_noise_m, 0.0, lim::kMaxJitterM);
  check_within(m, "heading_noise_deg", out.heading_noise_deg, 0.0, lim::kMaxHeadingDeg);
}

// The paper's milestone.
void read_milestone(MapReader& m, MilestoneSpec& out) {
  m.choice("mode", out.mode, {MilestoneMode::kAuto, MilestoneMode::kMarker, MilestoneMode::kFixed});
  if (m.has("point")) {
    const std::vector<double> v = number_list(m, "point", 2, "[x_m, y_m]");
    for (int i = 0; i < 2; ++i) check_within(m, "point", v[i], -lim::kMaxCoordinateM, lim::kMaxCoordinateM);
    out.point_m = {v[0], v[1]};
  }
  // Without a point a fixed milestone would sit at the origin, silently.
  check(out.mode != MilestoneMode::kFixed || m.has("point"), m, "mode", "fixed needs a point: [x_m, y_m]");
  m.number("radius_m", out.radius_m);
  check(out.radius_m > 0.0, m, "radius_m", "must be > 0");
  check_within(m, "radius_m", out.radius_m, 0.0, lim::kMaxDistanceM);
}

// The planner oracle that rejects scenarios without a path.
void read_feasibility(MapReader& m, FeasibilitySpec& out) {
  m.boolean("require_path", out.require_path);
  m.number("margin_m", out.margin_m);
  m.integer("max_expansions", out.max_expansions);
  check(out.margin_m >= 0.0 && out.margin_m <= 0.5, m, "margin_m", "must be in [0, 0.5]");
  check_within(m, "max_expansions", out.max_expansions, 1, lim::kMaxExpansions);
}

// Moving traffic: its size is bounded (vehicles x horizon / period poses).
void read_traffic(MapReader& m, TrafficSpec& out) {
  m.choice("source", out.source, {TrafficSource::kNone, TrafficSource::kSumo});
  m.range("vehicles", out.vehicles);
  m.range("departures_s", out.departures_s);
  m.range("speed_m_s", out.speed_m_s);
  m.number("ahead_gap_m", out.ahead_gap_m);
  m.number("entry_clearance_m", out.entry_clearance_m);
  m.number("horizon_s", out.horizon_s);
  m.number("period_s", out.period_s);
  m.boolean("reactive", out.reactive);
  m.boolean("parking_manoeuvres", out.parking_manoeuvres);
  m.range("leaving", out.leaving);
  m.range("entering", out.entering);
  m.range("pedestrians", out.pedestrians);
  m.range("walking_speed_m_s", out.walking_speed_m_s);
  m.number("pedestrian_clearance_m", out.pedestrian_clearance_m);
  check_within(m, "vehicles", out.vehicles, 0.0, lim::kMaxTrafficVehicles);
  check_within(m, "pedestrians", out.pedestrians, 0.0, lim::kMaxTrafficVehicles);
  check(out.walking_speed_m_s.lo > 0.0, m, "walking_speed_m_s", "must be > 0");
  check_within(m, "walking_speed_m_s", out.walking_speed_m_s, 0.0, lim::kMaxWalkingSpeedM_S);
  check_within(m, "pedestrian_clearance_m", out.pedestrian_clearance_m, 0.0, lim::kMaxDistanceM);
  check_within(m, "leaving", out.leaving, 0.0, lim::kMaxTrafficVehicles);
  check_within(m, "entering", out.entering, 0.0, lim::kMaxTrafficVehicles);
  check_within(m, "departures_s", out.departures_s, 0.0, lim::kMaxTrafficHorizonS);
  check(out.speed_m_s.lo > 0.0, m, "speed_m_s", "must be > 0");
  check_within(m, "speed_m_s", out.speed_m_s, 0.0, lim::kMaxTrafficSpeedM_S);
  check_within(m, "ahead_gap_m", out.ahead_gap_m, 0.0, lim::kMaxDistanceM);
  check_within(m, "entry_clearance_m", out.entry_clearance_m, 0.0, lim::kMaxDistanceM);
  check(out.horizon_s > 0.0, m, "horizon_s", "must be > 0");
  check_within(m, "horizon_s", out.horizon_s, 0.0, lim::kMaxTrafficHorizonS);
  check_within(m, "period_s", out.period_s, lim::kMinTrafficPeriodS, 1.0);
  const double most = out.vehicles.hi + out.pedestrians.hi +
                      (out.parking_manoeuvres ? out.leaving.hi + out.entering.hi : 0.0);
  const double poses = most * out.horizon_s / out.period_s;
  check(poses <= lim::kMaxTrafficPoses, m, "horizon_s",
        "vehicles x horizon_s / period_s must be at most 200000 poses (docs/input_limits.md), found " +
            std::to_string(static_cast<long long>(poses)));
}

}  // namespace

ScenarioSpec parse_scenario_spec(const std::string& yaml_text, const std::string& file) {
  const YAML::Node root = parse_yaml(yaml_text, file);
  if (!root || root.IsNull()) throw_input_error(file, 0, "empty scenario file");
  ScenarioSpec spec;
  spec.file = file;
  spec.name = std::filesystem::path(file).stem().string();
  MapReader r(root, file, "");
  record_key_lines(root, "", &spec.key_lines);
  r.text("name", spec.name);
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  auto resolve = [&](std::string& p) {
    if (!p.empty() && std::filesystem::path(p).is_relative()) p = (base / p).lexically_normal().string();
  };
  r.map("lot", [&](MapReader& m) {
    m.text("dir", spec.lot.dir);
    m.text("net_file", spec.lot.net_file);
    m.text("additional_file", spec.lot.additional_file);
    m.boolean("walls", spec.lot.walls);
    m.boolean("curbs", spec.lot.curbs);
  });
  if (spec.lot.dir.empty() && (spec.lot.net_file.empty() || spec.lot.additional_file.empty())) {
    r.fail(root, "lot", "needs 'dir' or both 'net_file' and 'additional_file'");
  }
  resolve(spec.lot.dir);
  resolve(spec.lot.net_file);
  resolve(spec.lot.additional_file);
  r.map("slots", [&](MapReader& m) { read_slots(m, spec.slots); });
  r.map("occupancy", [&](MapReader& m) { read_occupancy(m, spec.occupancy); });
  r.map("parked_cars", [&](MapReader& m) { read_parked_cars(m, spec.parked_cars); });
  r.map("obstacles", [&](MapReader& m) { read_obstacles(m, spec.obstacles); });
  r.map("target", [&](MapReader& m) { read_target(m, spec.target); });
  r.map("start", [&](MapReader& m) { read_start(m, spec.start); });
  if (spec.target.choice == TargetChoice::kNearest && (spec.start.mode == StartMode::kLane || spec.start.mode == StartMode::kPath)) {
    r.fail(root["target"], "target.choose", "nearest needs start.mode fixed or marker (the start is drawn from the target in lane mode)");
  }
  r.map("milestone", [&](MapReader& m) { read_milestone(m, spec.milestone); });
  r.text("vehicle", spec.vehicle);
  r.text("sensor", spec.sensor);
  r.choice("direction", spec.direction, {ParkingDirection::kForward, ParkingDirection::kReverse, ParkingDirection::kEither});
  r.integer("max_attempts", spec.max_attempts);
  check_within(r, "max_attempts", spec.max_attempts, 1, lim::kMaxAttempts);
  r.map("feasibility", [&](MapReader& m) { read_feasibility(m, spec.feasibility); });
  r.map("traffic", [&](MapReader& m) { read_traffic(m, spec.traffic); });
  // Each within its bound, the two multiply: a scenario's worst case is
  // every attempt's search run to its end.
  const double worst_expansions = static_cast<double>(spec.max_attempts) * spec.feasibility.max_expansions;
  check(!spec.feasibility.require_path || worst_expansions <= lim::kMaxAttemptExpansions, r, "feasibility",
        "max_attempts x max_expansions must be at most 100000000 (docs/input_limits.md), found " +
            std::to_string(static_cast<long long>(worst_expansions)));
  r.finish();
  return spec;
}

ScenarioSpec load_scenario_spec(const std::string& path) {
  return parse_scenario_spec(read_text_file(path), path);
}

ScenarioSpec load_scenario_spec_with(const std::string& path, const std::string& overrides_yaml,
                                     const std::string& overrides_name) {
  const std::string text = read_text_file(path);
  ScenarioSpec spec = parse_scenario_spec(text, path);
  const YAML::Node over = parse_yaml(overrides_yaml, overrides_name);
  if (over.IsNull()) return spec;
  if (!over.IsMap()) throw_input_error(overrides_name, 0, "must be a mapping of scenario keys to override");
  YAML::Emitter emitted;
  emitted << merged_yaml(parse_yaml(text, path), over);
  ScenarioSpec merged;
  try {
    merged = parse_scenario_spec(emitted.c_str(), path);  // lot paths still resolve against the file's folder
  } catch (const InputError& e) {
    throw_input_error(overrides_name, 0, unlocated(e.what(), path));
  }
  // Later checks (the generator's) name the file's line of a key it gives,
  // and no line for a key the overrides set: the merged text's lines are
  // no file's.
  merged.file = path + " with " + overrides_name;
  merged.key_lines = spec.key_lines;
  std::function<void(const YAML::Node&, const std::string&)> mark = [&](const YAML::Node& n, const std::string& prefix) {
    for (const auto& kv : n) {
      const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      merged.key_lines[key] = 0;
      if (kv.second.IsMap()) mark(kv.second, key);
    }
  };
  mark(over, "");
  return merged;
}

namespace {
void emit_range(YAML::Emitter& out, const char* key, const Range& r) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << r.lo << r.hi << YAML::EndSeq;
}
// occupancy: its source and probability, and the SUMO demand of a traffic run.
void emit_occupancy(YAML::Emitter& out, const OccupancySpec& o) {
  out << YAML::Key << "occupancy" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "source" << YAML::Value << to_string(o.source);
  out << YAML::Key << "probability" << YAML::Value << o.probability;
  if (o.count) emit_range(out, "count", *o.count);
  if (!o.pattern.empty()) out << YAML::Key << "pattern" << YAML::Value << o.pattern;
  out << YAML::Key << "demand" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "arrival_rate_per_h" << YAML::Value << o.demand.arrival_rate_per_h;
  out << YAML::Key << "duration_mean_s" << YAML::Value << o.demand.duration_mean_s;
  out << YAML::Key << "duration_std_s" << YAML::Value << o.demand.duration_std_s;
  out << YAML::Key << "min_duration_s" << YAML::Value << o.demand.min_duration_s;
  out << YAML::Key << "warmup_s" << YAML::Value << o.demand.warmup_s;
  out << YAML::Key << "snapshot_interval_s" << YAML::Value << o.demand.snapshot_interval_s;
  out << YAML::Key << "snapshots" << YAML::Value << o.demand.snapshots;
  out << YAML::Key << "vehicle_types" << YAML::Value << YAML::BeginSeq;
  for (const VehicleTypeSpec& t : o.demand.vehicle_types) {
    out << YAML::BeginMap << YAML::Key << "id" << YAML::Value << t.id << YAML::Key << "length_m" << YAML::Value
        << t.length_m << YAML::Key << "width_m" << YAML::Value << t.width_m << YAML::Key << "probability"
        << YAML::Value << t.probability << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
}
}  // namespace

std::string scenario_spec_to_yaml(const ScenarioSpec& spec) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << spec.name;
  out << YAML::Key << "lot" << YAML::Value << YAML::BeginMap;
  if (!spec.lot.dir.empty()) out << YAML::Key << "dir" << YAML::Value << spec.lot.dir;
  if (!spec.lot.net_file.empty()) out << YAML::Key << "net_file" << YAML::Value << spec.lot.net_file;
  if (!spec.lot.additional_file.empty()) out << YAML::Key << "additional_file" << YAML::Value << spec.lot.additional_file;
  out << YAML::Key << "walls" << YAML::Value << spec.lot.walls;
  out << YAML::Key << "curbs" << YAML::Value << spec.lot.curbs;
  out << YAML::EndMap;
  out << YAML::Key << "slots" << YAML::Value << YAML::BeginMap;
  if (spec.slots.width_m) emit_range(out, "width_m", *spec.slots.width_m);
  if (spec.slots.length_m) emit_range(out, "length_m", *spec.slots.length_m);
  emit_range(out, "aisle_offset_m", spec.slots.aisle_offset_m);
  out << YAML::EndMap;
  emit_occupancy(out, spec.occupancy);
  const ParkedCarSpec& c = spec.parked_cars;
  out << YAML::Key << "parked_cars" << YAML::Value << YAML::BeginMap;
  emit_range(out, "length_m", c.length_m);
  emit_range(out, "width_m", c.width_m);
  out << YAML::Key << "lateral_jitter_m" << YAML::Value << c.lateral_jitter_m;
  out << YAML::Key << "longitudinal_jitter_m" << YAML::Value << c.longitudinal_jitter_m;
  out << YAML::Key << "heading_jitter_deg" << YAML::Value << c.heading_jitter_deg;
  out << YAML::Key << "flip_probability" << YAML::Value << c.flip_probability;
  out << YAML::EndMap;
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginMap;
  emit_range(out, "count", spec.obstacles.count);
  emit_range(out, "size_m", spec.obstacles.size_m);
  out << YAML::EndMap;
  out << YAML::Key << "target" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "choose" << YAML::Value << to_string(spec.target.choice);
  if (!spec.target.id.empty()) out << YAML::Key << "id" << YAML::Value << spec.target.id;
  out << YAML::EndMap;
  const StartSpec& s = spec.start;
  out << YAML::Key << "start" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mode" << YAML::Value << to_string(s.mode);
  emit_range(out, "distance_m", s.distance_m);
  emit_range(out, "lateral_m", s.lateral_m);
  out << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginSeq << s.pose.x_m << s.pose.y_m
      << rad_to_deg(s.pose.heading_rad) << YAML::EndSeq;
  emit_range(out, "path_remaining", s.path_remaining);
  out << YAML::Key << "position_noise_m" << YAML::Value << s.position_noise_m;
  out << YAML::Key << "heading_noise_deg" << YAML::Value << s.heading_noise_deg;
  out << YAML::EndMap;
  out << YAML::Key << "milestone" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mode" << YAML::Value << to_string(spec.milestone.mode);
  out << YAML::Key << "point" << YAML::Value << YAML::Flow << YAML::BeginSeq << spec.milestone.point_m.x()
      << spec.milestone.point_m.y() << YAML::EndSeq;
  out << YAML::Key << "radius_m" << YAML::Value << spec.milestone.radius_m;
  out << YAML::EndMap;
  out << YAML::Key << "vehicle" << YAML::Value << spec.vehicle;
  out << YAML::Key << "sensor" << YAML::Value << spec.sensor;
  out << YAML::Key << "direction" << YAML::Value << to_string(spec.direction);
  out << YAML::Key << "max_attempts" << YAML::Value << spec.max_attempts;
  out << YAML::Key << "feasibility" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "require_path" << YAML::Value << spec.feasibility.require_path;
  out << YAML::Key << "margin_m" << YAML::Value << spec.feasibility.margin_m;
  out << YAML::Key << "max_expansions" << YAML::Value << spec.feasibility.max_expansions;
  out << YAML::EndMap;
  if (spec.traffic.source != TrafficSource::kNone) {
    const TrafficSpec& t = spec.traffic;
    out << YAML::Key << "traffic" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "source" << YAML::Value << to_string(t.source);
    emit_range(out, "vehicles", t.vehicles);
    emit_range(out, "departures_s", t.departures_s);
    emit_range(out, "speed_m_s", t.speed_m_s);
    out << YAML::Key << "ahead_gap_m" << YAML::Value << t.ahead_gap_m;
    out << YAML::Key << "entry_clearance_m" << YAML::Value << t.entry_clearance_m;
    out << YAML::Key << "horizon_s" << YAML::Value << t.horizon_s;
    out << YAML::Key << "period_s" << YAML::Value << t.period_s;
    out << YAML::Key << "reactive" << YAML::Value << t.reactive;
    if (t.parking_manoeuvres) {  // absent otherwise: the dumps of specs without it stay as they were
      out << YAML::Key << "parking_manoeuvres" << YAML::Value << true;
      emit_range(out, "leaving", t.leaving);
      emit_range(out, "entering", t.entering);
    }
    if (t.pedestrians.hi > 0.0) {  // absent otherwise, as above
      emit_range(out, "pedestrians", t.pedestrians);
      emit_range(out, "walking_speed_m_s", t.walking_speed_m_s);
      out << YAML::Key << "pedestrian_clearance_m" << YAML::Value << t.pedestrian_clearance_m;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace parkrl
