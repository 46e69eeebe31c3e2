#include "scenario/occupancy.h"

#include <cmath>
#include <numeric>

namespace parkrl {

std::vector<SlotOccupancy> draw_occupancy(const OccupancySpec& spec, int slot_count,
                                          const std::vector<OccupancySnapshot>& snapshots, Rng& rng) {
  std::vector<SlotOccupancy> out(static_cast<size_t>(slot_count));
  switch (spec.source) {
    case OccupancySource::kNone:
      break;
    case OccupancySource::kRandom:
      if (spec.count) {
        // An exact number: a partial Fisher-Yates shuffle picks the slots.
        const int n = std::min(slot_count, static_cast<int>(std::lround(rng.uniform(spec.count->lo, spec.count->hi))));
        std::vector<int> order(static_cast<size_t>(slot_count));
        std::iota(order.begin(), order.end(), 0);
        for (int i = 0; i < n; ++i) {
          const int j = i + static_cast<int>(rng.uniform_index(static_cast<uint64_t>(slot_count - i)));
          std::swap(order[i], order[j]);
          out[order[i]].occupied = true;
        }
      } else {
        for (SlotOccupancy& s : out) s.occupied = rng.bernoulli(spec.probability);
      }
      break;
    case OccupancySource::kPattern:
      for (int i = 0; i < slot_count; ++i) {
        const char c = spec.pattern[static_cast<size_t>(i)];
        out[i].occupied = c == 'X' || (c == '?' && rng.bernoulli(spec.probability));
      }
      break;
    case OccupancySource::kSumo: {
      const OccupancySnapshot& snap = snapshots[rng.uniform_index(snapshots.size())];
      for (const SlotOccupant& o : snap.occupants) {
        out[o.slot] = {true, o.vehicle_type, o.footprint.length_m, o.footprint.width_m};
      }
      break;
    }
  }
  return out;
}

}  // namespace parkrl
