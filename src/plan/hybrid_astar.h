// HybridAStar: a search-based parker after Dolgov et al. (2008) "Practical
// search techniques in path planning for autonomous driving", as in
// Autoware's freespace planner. Continuous (x, y, heading) states of the rear
// axle, kept one per lattice cell; forward and reverse arcs at several
// steering angles; costs for reverse, cusps and steering; heuristic the
// maximum of the obstacle-free Reeds-Shepp distance and a 2-D grid Dijkstra
// over obstacles; a Reeds-Shepp shot to the goal (analytic expansion) every
// few expansions. The goal is the target slot's centre at each accepted
// heading of the scenario's direction, poses shifted along the slot as far
// as the slot leaves room (any of them parks), and "funnel" poses: the way
// out of a tight slot at full lock, back and forth, driven in reverse order
// is a way in (a shot to a funnel pose continues along it). Construct once per scenario (the grid
// heuristic and the collision buckets are built then); plan() is not
// thread-safe (scratch state), use one planner per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "plan/footprint_checker.h"
#include "plan/grid_heuristic.h"
#include "plan/planned_path.h"
#include "plan/planner_config.h"
#include "plan/reeds_shepp.h"
#include "scenario/scenario.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

class HybridAStar {
 public:
  HybridAStar(const Scenario& scenario, const VehicleParams& vehicle, const PlannerConfig& config = {});
  ~HybridAStar();

  // A path from the body-centre pose `start` to the target. "No path" is a
  // result (found = false, with the reason), not an error.
  PlanResult plan(const Pose2& start) const;
  // The analytic expansion alone: a collision-free Reeds-Shepp shot (plain
  // or into a funnel) from `start` to the target, or "no path". No search:
  // HOPE's test of whether the rest can be driven on a curve.
  PlanResult shot(const Pose2& start) const;

  // The rear-axle pose of a body-centre pose, and back.
  Pose2 rear_of(const Pose2& centre) const;
  Pose2 centre_of(const Pose2& rear) const;
  double turning_radius_m() const { return radius_m_; }
  const FootprintChecker& checker() const { return checker_; }
  // Whether the body-centre pose is clear, with the margin that applies
  // there (the smaller slot margin near the target).
  bool pose_free(const Pose2& centre) const;

 private:
  struct Goal {
    Pose2 rear;
    int heading = 0;  // index into the target's goal headings
    bool shifted = false;  // a shifted or funnel goal: shots only, not the heuristic
    std::shared_ptr<const GridHeuristic> grid;
    // A funnel goal: a pose on a back-and-forth way out of the slot; the
    // path continues along `tail` (rear axle, park direction) to the slot.
    std::vector<GearPose> tail;
    double tail_cost_m = 0.0;
  };
  void add_funnels(const Goal& goal);
  struct Search;
  struct Shot;
  struct Query;
  double heuristic_m(const Pose2& rear) const;
  // One search with or without the funnel goals, within a share of the
  // limits, with the given clearance near the slot.
  // `shot_only`: the start node's shot, no expansion.
  PlanResult search(const Pose2& start, bool funnels, double budget_share, double slot_margin_m, bool shot_only) const;
  // The search's stages (hybrid_astar.cpp): its settings, a pose's lattice
  // cell and clearance, a node's arc, shots from a node, a node's
  // children, and the path of a solution. Nodes are indices into Search.
  Query make_query(const Pose2& start, bool funnels, double slot_margin_m) const;
  uint64_t cell_of(const Query& q, const Pose2& rear) const;
  bool clear(const Query& q, const Pose2& centre) const;
  bool arc_clear(const Query& q, const Search& s, int node) const;
  bool shot_clear(const Query& q, Search& s, const Pose2& from, const Shot& shot) const;
  double shot_cost(const Search& s, int node, const Shot& shot) const;
  bool try_shot(const Query& q, Search& s, int node, Shot* out) const;
  void expand(const Query& q, Search& s, int node) const;
  void write_path(const Query& q, const Search& s, int found_node, const Shot& found, PlanResult* result) const;
  bool pose_free(const Pose2& centre, double slot_margin_m) const;

  Scenario scenario_;
  VehicleParams vehicle_;
  PlannerConfig config_;
  double max_steer_rad_;
  double radius_m_;
  FootprintChecker checker_;
  OrientedBox near_slot_;  // the target slot, grown: the slot margin applies inside
  std::vector<Goal> goals_;
  std::unique_ptr<ReedsShepp> rs_;
};

}  // namespace parkrl
