#include "sumo/occupancy_sim.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

#include "core/error.h"
#include "core/rng.h"

#include "libsumo_session.h"

namespace parkrl {

void ensure_sumo_home() { setenv("SUMO_HOME", "/usr/share/sumo", 0); }

namespace {

const VehicleTypeSpec& draw_type(const std::vector<VehicleTypeSpec>& types, Rng& rng) {
  double total = 0.0;
  for (const auto& t : types) total += t.probability;
  double u = rng.uniform(0.0, total);
  for (const auto& t : types) {
    if (u < t.probability) return t;
    u -= t.probability;
  }
  return types.back();
}

// Per parking area: the route to its edge, its capacity and the vehicles
// bound for it.
struct AreaState {
  std::string route_id;
  int capacity = 0;
  std::set<std::string> assigned;
};

void add_vehicle_types(const SumoDemand& demand) {
  for (const VehicleTypeSpec& t : demand.vehicle_types) {
    libsumo::VehicleType::copy("DEFAULT_VEHTYPE", t.id);
    libsumo::VehicleType::setLength(t.id, t.length_m);
    libsumo::VehicleType::setWidth(t.id, t.width_m);
  }
}

std::vector<AreaState> add_area_routes(const LotSpec& lot) {
  std::vector<AreaState> areas(lot.areas.size());
  for (size_t a = 0; a < lot.areas.size(); ++a) {
    const LaneSpec* lane = lot.find_lane(lot.areas[a].lane_id);
    areas[a].route_id = "route_" + lot.areas[a].id;
    areas[a].capacity = static_cast<int>(lot.areas[a].slot_indices.size());
    libsumo::Route::add(areas[a].route_id, {lane->edge_id});
  }
  return areas;
}

// A new vehicle bound for an area with room, the area drawn with weights of
// its free places, parking for a drawn duration; none when the lot is full.
void add_arrival(const LotSpec& lot, const SumoDemand& demand, std::vector<AreaState>& areas, Rng& rng,
                 long* vehicle_count) {
  double free_total = 0.0;
  for (const AreaState& s : areas) free_total += std::max(0, s.capacity - static_cast<int>(s.assigned.size()));
  if (free_total <= 0.0) return;
  double u = rng.uniform(0.0, free_total);
  size_t pick = 0;
  for (; pick + 1 < areas.size(); ++pick) {
    const double f = std::max(0, areas[pick].capacity - static_cast<int>(areas[pick].assigned.size()));
    if (u < f) break;
    u -= f;
  }
  const std::string id = "veh" + std::to_string((*vehicle_count)++);
  const VehicleTypeSpec& type = draw_type(demand.vehicle_types, rng);
  const double duration_s = std::max(demand.min_duration_s, rng.normal(demand.duration_mean_s, demand.duration_std_s));
  libsumo::Vehicle::add(id, areas[pick].route_id, type.id);
  libsumo::Vehicle::setStop(id, lot.areas[pick].id, 1.0, 0, duration_s, libsumo::STOP_PARKING | libsumo::STOP_PARKING_AREA);
  areas[pick].assigned.insert(id);
}

// The parked vehicles at `time_s`, each on the slot whose front its front
// is at (within 0.5 m), in slot order.
OccupancySnapshot take_snapshot(const LotSpec& lot, double time_s) {
  OccupancySnapshot snap;
  snap.time_s = time_s;
  for (size_t a = 0; a < lot.areas.size(); ++a) {
    for (const std::string& vid : libsumo::ParkingArea::getVehicleIDs(lot.areas[a].id)) {
      const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(vid);
      const Vec2 front(p.x, p.y);
      int best = -1;
      double best_d = 0.5;  // a parked car's front is at its slot's front
      for (int s : lot.areas[a].slot_indices) {
        const double d = (lot.slots[s].sumo_front_m() - front).norm();
        if (d < best_d) best = s, best_d = d;
      }
      if (best < 0) continue;
      const std::string type = libsumo::Vehicle::getTypeID(vid);
      const double length_m = libsumo::VehicleType::getLength(type);
      const double heading_rad = navi_deg_to_heading_rad(libsumo::Vehicle::getAngle(vid));
      OrientedBox box{front - 0.5 * length_m * heading_dir(heading_rad), heading_rad, length_m,
                      libsumo::VehicleType::getWidth(type)};
      snap.occupants.push_back({best, type, box});
    }
  }
  std::sort(snap.occupants.begin(), snap.occupants.end(),
            [](const SlotOccupant& x, const SlotOccupant& y) { return x.slot < y.slot; });
  return snap;
}

}  // namespace

std::vector<OccupancySnapshot> simulate_occupancy(const LotSpec& lot, const SumoDemand& demand, uint64_t seed) {
  if (lot.net_file.empty() || lot.additional_file.empty()) {
    throw InputError("lot '" + lot.name + "': SUMO occupancy needs the lot's SUMO files");
  }
  if (demand.vehicle_types.empty()) throw InputError("lot '" + lot.name + "': SUMO demand has no vehicle types");
  ensure_sumo_home();
  const std::lock_guard<std::mutex> lock(sumo_run::libsumo_mutex());
  Rng rng(seed);
  std::vector<OccupancySnapshot> snapshots;
  try {
    const sumo_run::Session session(sumo_run::command(lot.net_file, lot.additional_file, 1.0, seed));
    add_vehicle_types(demand);
    std::vector<AreaState> areas = add_area_routes(lot);
    const double p_arrival = std::min(1.0, demand.arrival_rate_per_h / 3600.0);
    const double end_s = demand.warmup_s + demand.snapshot_interval_s * (demand.snapshots - 1);
    int next_snapshot = 0;
    long vehicle_count = 0;
    for (double t = 0.0; next_snapshot < demand.snapshots; t += 1.0) {
      for (const std::string& gone : libsumo::Simulation::getArrivedIDList()) {
        for (AreaState& s : areas) s.assigned.erase(gone);
      }
      if (rng.bernoulli(p_arrival)) add_arrival(lot, demand, areas, rng, &vehicle_count);
      libsumo::Simulation::step();
      if (t + 1.0 >= demand.warmup_s + demand.snapshot_interval_s * next_snapshot - 1e-9) {
        snapshots.push_back(take_snapshot(lot, t + 1.0));
        ++next_snapshot;
      }
      if (t > end_s + 1.0) break;
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // libsumo reports bad files as exceptions
    throw InputError("lot '" + lot.name + "': SUMO run failed: " + e.what());
  }
  return snapshots;
}

}  // namespace parkrl
