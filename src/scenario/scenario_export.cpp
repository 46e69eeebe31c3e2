#include "scenario/scenario_export.h"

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
      if (s.id == "car:" + sc.slots[i].id) cars[i] = &s;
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
  write_file(fs::path(dir) / files.additional, additional_xml(out));
  write_file(fs::path(dir) / files.routes, routes_xml(out));
  // Long enough for every parked vehicle to drive in one after another.
  const double end_s = 60.0 + 2.0 * static_cast<double>(out.vehicles.size()) + 120.0;
  write_file(fs::path(dir) / files.config, sumocfg_xml(files.net, files.additional, files.routes, end_s));
  return files;
}

}  // namespace parkrl
