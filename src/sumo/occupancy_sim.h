// Occupancy from a real SUMO run: vehicles arrive at the lot, park in its
// parkingAreas for a drawn duration and leave; snapshots record which slots
// hold which vehicle. libsumo runs in-process and is one global simulation
// per process, so calls are serialised by a mutex (thread-safe, not parallel).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sumo/lot.h"

namespace parkrl {

struct VehicleTypeSpec {
  std::string id = "passenger";
  double length_m = 4.6;
  double width_m = 1.85;
  double probability = 1.0;  // relative weight among the types
};

struct SumoDemand {
  double arrival_rate_per_h = 180.0;  // Poisson arrivals of parking vehicles
  double duration_mean_s = 1800.0;    // parking duration, normal, clipped
  double duration_std_s = 900.0;
  double min_duration_s = 60.0;
  double warmup_s = 1800.0;           // first snapshot time
  double snapshot_interval_s = 120.0;
  int snapshots = 16;
  std::vector<VehicleTypeSpec> vehicle_types{VehicleTypeSpec{}};
};

struct SlotOccupant {
  int slot = -1;  // index into LotSpec::slots
  std::string vehicle_type;
  OrientedBox footprint;  // where SUMO put the vehicle
};

struct OccupancySnapshot {
  double time_s = 0.0;
  std::vector<SlotOccupant> occupants;  // sorted by slot
};

// Runs the demand on the lot's own SUMO files (lot.net_file,
// lot.additional_file) with SUMO's --seed set from `seed`.
std::vector<OccupancySnapshot> simulate_occupancy(const LotSpec& lot, const SumoDemand& demand, uint64_t seed);

// Sets SUMO_HOME to Debian's /usr/share/sumo when unset (SUMO needs it to find
// its XML schemas offline; docs/toolchain.md).
void ensure_sumo_home();

}  // namespace parkrl
