// GridHeuristic: the obstacle-aware half of Hybrid A*'s heuristic. A 2-D
// Dijkstra over an 8-connected grid of the lot, from the goal outwards, gives
// every cell the length of the shortest path of a point that keeps
// `clearance_m` from every static. With the car's half width as clearance it
// never overestimates what the rear axle must drive. Immutable after
// construction; thread-safe to share.
#pragma once

#include <limits>
#include <vector>

#include "core/geometry.h"
#include "scenario/scenario.h"

namespace parkrl {

class GridHeuristic {
 public:
  // Cells whose centre lies within `clearance_m` of a static are blocked;
  // the goal's own cell never is.
  GridHeuristic(const Scenario& scenario, const Vec2& goal_m, double clearance_m, double resolution_m);

  // Shortest obstacle-free distance from `p_m` to the goal; infinity when
  // it cannot be reached or lies outside the grid.
  double distance_m(const Vec2& p_m) const;
  bool reachable(const Vec2& p_m) const { return distance_m(p_m) < kUnreached; }
  int cells() const { return nx_ * ny_; }

  static constexpr double kUnreached = std::numeric_limits<double>::infinity();

 private:
  int index(int ix, int iy) const { return iy * nx_ + ix; }

  Vec2 origin_m_;
  double resolution_m_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<float> distance_m_;
};

}  // namespace parkrl
