#include "sumo/traffic_sim.h"

#include <libsumo/libsumo.h>

#include <cmath>
#include <map>

#include "core/error.h"
#include "sumo/occupancy_sim.h"
#include "sumo/writer.h"

#include "libsumo_session.h"

namespace parkrl {

namespace {

// A type of its own for departure `id`, copied from SUMO's `base`: its
// size and speed, and no random deviation from that speed.
std::string add_type(const std::string& base, const std::string& id, const TrafficDeparture& d) {
  const std::string type = id + "_type";
  libsumo::VehicleType::copy(base, type);
  libsumo::VehicleType::setLength(type, d.length_m);
  libsumo::VehicleType::setWidth(type, d.width_m);
  libsumo::VehicleType::setMaxSpeed(type, d.max_speed_m_s);
  libsumo::VehicleType::setSpeedDeviation(type, 0.0);
  return type;
}

// A pedestrian walks one edge, on SUMO's striping model, which keeps it to
// a stripe of the lane (measured with SUMO 1.15 on the bay aisle: along its
// outer edge, beside the bays' mouths).
void add_pedestrian(const std::string& id, const TrafficDeparture& d) {
  libsumo::Person::add(id, d.edge_id, d.depart_pos_m, d.depart_s, add_type("DEFAULT_PEDTYPE", id, d));
  libsumo::Person::appendWalkingStage(id, {d.edge_id}, d.walk_to_pos_m);
}

// One route per edge, one vehicle type per departure (its own size and
// speed). Drivers without SUMO's random dawdling (sigma) and speed factor,
// so that the same departures drive the same tracks in any SUMO run: the
// exported files replay them (scenario/scenario_export.h). The variety
// comes from the drawn departures and speeds.
void add_departures(const std::vector<TrafficDeparture>& departures) {
  std::map<std::string, std::string> routes;
  for (size_t i = 0; i < departures.size(); ++i) {
    const TrafficDeparture& d = departures[i];
    const std::string id = "traffic" + std::to_string(i);
    if (d.pedestrian) {
      add_pedestrian(id, d);
      continue;
    }
    auto [route, fresh] = routes.try_emplace(d.edge_id, "traffic_route_" + std::to_string(routes.size()));
    if (fresh) libsumo::Route::add(route->second, {d.edge_id});
    const std::string type = add_type("DEFAULT_VEHTYPE", id, d);
    libsumo::VehicleType::setImperfection(type, 0.0);
    const std::string arrival = d.stop_pos_m >= 0.0 ? sumo_number(d.stop_pos_m) : std::string("max");
    libsumo::Vehicle::add(id, route->second, type, sumo_number(d.depart_s), "first", sumo_number(d.depart_pos_m),
                          d.depart_standing ? "0" : "max", "current", arrival);
    // A stop set before the vehicle enters holds (measured with SUMO
    // 1.15: it stops at the position to the centimetre, then arrives there).
    if (d.stop_pos_m >= 0.0) libsumo::Vehicle::setStop(id, d.edge_id, d.stop_pos_m, 0, d.stop_s);
  }
}

// Appends the pose of vehicle or pedestrian `id` (body centre: SUMO reports
// a vehicle's front bumper; a person's position is taken as its centre, its
// footprint being half a metre) to its track; one seen for the first time
// starts a track at time_s.
void record_one(const std::string& id, bool pedestrian, double time_s, const std::vector<TrafficDeparture>& departures,
                std::map<int, TrafficVehicle>* tracks) {
  const int i = std::stoi(id.substr(7));  // "traffic<i>"
  auto [it, fresh] = tracks->try_emplace(i);
  TrafficVehicle& v = it->second;
  if (fresh) {
    const TrafficDeparture& d = departures[i];
    v.id = id;
    v.length_m = d.length_m;
    v.width_m = d.width_m;
    v.pedestrian = d.pedestrian;
    v.walk_to_pos_m = d.walk_to_pos_m;
    v.edge_id = d.edge_id;
    v.depart_s = d.depart_s;
    v.depart_pos_m = d.depart_pos_m;
    v.depart_standing = d.depart_standing;
    v.stop_pos_m = d.stop_pos_m;
    v.stop_s = d.stop_s;
    v.max_speed_m_s = d.max_speed_m_s;
    v.start_s = time_s;
  }
  if (pedestrian) {
    const libsumo::TraCIPosition p = libsumo::Person::getPosition(id);
    v.poses.push_back({p.x, p.y, navi_deg_to_heading_rad(libsumo::Person::getAngle(id))});
    return;
  }
  const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(id);
  const double heading_rad = navi_deg_to_heading_rad(libsumo::Vehicle::getAngle(id));
  const Vec2 centre = Vec2(p.x, p.y) - 0.5 * v.length_m * heading_dir(heading_rad);
  v.poses.push_back({centre.x(), centre.y(), heading_rad});
}

void record(double time_s, const std::vector<TrafficDeparture>& departures, std::map<int, TrafficVehicle>* tracks) {
  for (const std::string& id : libsumo::Vehicle::getIDList()) record_one(id, false, time_s, departures, tracks);
  for (const std::string& id : libsumo::Person::getIDList()) record_one(id, true, time_s, departures, tracks);
}

}  // namespace

ScenarioTraffic simulate_traffic(const LotSpec& lot, const std::vector<TrafficDeparture>& departures,
                                 const TrafficRun& run, uint64_t seed) {
  if (lot.net_file.empty() || lot.additional_file.empty()) {
    throw InputError("lot '" + lot.name + "': SUMO traffic needs the lot's SUMO files");
  }
  ScenarioTraffic traffic;
  traffic.period_s = run.period_s;
  if (departures.empty()) return traffic;
  ensure_sumo_home();
  const std::lock_guard<std::mutex> lock(sumo_run::libsumo_mutex());
  std::map<int, TrafficVehicle> tracks;
  try {
    std::vector<std::string> cmd = sumo_run::command(lot.net_file, lot.additional_file, run.period_s, seed);
    // A vehicle that cannot enter at its time is dropped, not held back:
    // one held back would appear later in the middle of a lane.
    cmd.insert(cmd.end(), {"--max-depart-delay", "0"});
    // Pedestrians without SUMO's random dawdling, as drivers without their
    // sigma: the same departures walk the same tracks in an exported run.
    cmd.insert(cmd.end(), {"--pedestrian.striping.dawdling", "0"});
    const sumo_run::Session session(cmd);
    add_departures(departures);
    const long steps = std::lround(run.horizon_s / run.period_s) + 1;
    for (long k = 0; k < steps; ++k) {
      libsumo::Simulation::step();
      record(static_cast<double>(k) * run.period_s, departures, &tracks);
    }
  } catch (const std::exception& e) {  // libsumo reports bad files and departures as exceptions
    throw InputError("lot '" + lot.name + "': SUMO traffic run failed: " + e.what());
  }
  for (auto& [i, v] : tracks) traffic.vehicles.push_back(std::move(v));
  return traffic;
}

}  // namespace parkrl
