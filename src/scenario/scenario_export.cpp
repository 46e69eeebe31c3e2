#include "scenario/scenario_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "sumo/writer.h"

namespace parkrl {

namespace {

// SUMO ids may not hold '/' in every context; slot ids do.
std::string sumo_id(const std::string& id) {
  std::string out = id;
  for (char& c : out) {
    if (c == '/' || c == ':' || c == ' ') c = '_';
  }
  return out;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

double traffic_start_s(const Scenario& sc) {
  size_t parked = 0;
  for (const StaticBox& s : sc.statics) parked += s.kind == StaticKind::kParkedCar ? 1 : 0;
  return std::ceil(60.0 + 2.0 * static_cast<double>(parked) + 10.0);
}

SumoFiles export_scenario_to_sumo(const Scenario& sc, const std::string& dir, const std::string& stem) {
  namespace fs = std::filesystem;
  SumoFiles files{stem + ".net.xml", stem + ".add.xml", stem + ".rou.xml", stem + ".sumocfg"};
  if (sc.net_file.empty() || !fs::exists(sc.net_file)) {
    throw InputError("scenario of lot '" + sc.lot_name + "': its network file '" + sc.net_file + "' is missing");
  }
  fs::copy_file(sc.net_file, fs::path(dir) / files.net, fs::copy_options::overwrite_existing);

  SumoExport out;
  auto lane_of = [&](const std::string& id) -> const ScenarioLane& {
    for (const ScenarioLane& l : sc.lanes) {
      if (l.id == id) return l;
    }
    throw InputError("scenario: slot on unknown lane '" + id + "'");
  };
  std::vector<const StaticBox*> cars(sc.slots.size(), nullptr);
  for (const StaticBox& s : sc.statics) {
    if (s.kind != StaticKind::kParkedCar) {
      out.statics.push_back(s);
      continue;
    }
    for (size_t i = 0; i < sc.slots.size(); ++i) {
      if (s.id == parked_car_id(sc.slots[i].id)) cars[i] = &s;
    }
  }
  for (size_t i = 0; i < sc.slots.size(); ++i) {
    const ScenarioSlot& slot = sc.slots[i];
    const ScenarioLane& lane = lane_of(slot.lane_id);
    const std::string area = sumo_id(slot.id);
    const OrientedBox& where = cars[i] ? cars[i]->box : slot.box;
    out.spaces.push_back({area, lane.id, lane.length_m, where, static_cast<int>(i) == sc.target.slot ? "target" : ""});
    if (cars[i]) {
      out.vehicles.push_back({"parked_" + area, area, lane.edge_id, where.length_m, where.width_m});
    }
  }
  out.markers.push_back({"start", "parkrl.start", sc.start.position(), sc.start.heading_rad, {}});
  out.markers.push_back({"milestone", "parkrl.milestone", sc.milestone_m, 0.0,
                         {{"radius_m", sumo_number(sc.milestone_radius_m)}}});
  // Long enough for every parked vehicle to drive in one after another.
  SumoTimes times;
  times.end_s = 60.0 + 2.0 * static_cast<double>(out.vehicles.size()) + 120.0;
  if (!sc.traffic.empty()) {
    // The traffic once the parked cars stand: its run's time 0 at a whole
    // second (a whole number of periods), at the step length it was recorded at.
    const double start_s = traffic_start_s(sc);
    for (const TrafficVehicle& v : sc.traffic.vehicles) {
      out.traffic.push_back({v.id, v.edge_id, start_s + v.depart_s, v.depart_pos_m, v.length_m, v.width_m,
                             v.max_speed_m_s, v.depart_standing, v.stop_pos_m, v.stop_s, v.pedestrian,
                             v.walk_to_pos_m});
    }
    std::stable_sort(out.traffic.begin(), out.traffic.end(),
                     [](const ExportTraffic& a, const ExportTraffic& b) { return a.depart_s < b.depart_s; });
    double horizon_s = 0.0;
    for (const TrafficVehicle& v : sc.traffic.vehicles) {
      horizon_s = std::max(horizon_s, v.start_s + sc.traffic.period_s * static_cast<double>(v.poses.size()));
    }
    times.end_s = std::max(times.end_s, start_s + horizon_s + 1.0);
    times.step_length_s = sc.traffic.period_s;
    times.drop_late_departures = true;
    times.steady_pedestrians = has_pedestrians(sc.traffic);
  }
  write_file(fs::path(dir) / files.additional, additional_xml(out));
  write_file(fs::path(dir) / files.routes, routes_xml(out));
  write_file(fs::path(dir) / files.config, sumocfg_xml(files.net, files.additional, files.routes, times));
  return files;
}

}  // namespace parkrl
