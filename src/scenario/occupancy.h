// Which slots hold a parked car, drawn from an OccupancySpec. Internal to
// the generator; thread-safe (the Rng is the caller's).
#pragma once

#include <string>
#include <vector>

#include "core/rng.h"
#include "scenario/spec.h"
#include "sumo/occupancy_sim.h"

namespace parkrl {

struct SlotOccupancy {
  bool occupied = false;
  std::string vehicle_type;  // SUMO occupancy: the vType SUMO parked there
  double length_m = 0.0;     // 0: draw from the spec's parked_cars ranges
  double width_m = 0.0;
};

std::vector<SlotOccupancy> draw_occupancy(const OccupancySpec& spec, int slot_count,
                                          const std::vector<OccupancySnapshot>& snapshots, Rng& rng);

}  // namespace parkrl
