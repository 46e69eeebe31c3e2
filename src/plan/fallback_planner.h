// FallbackPlanner: Hybrid A* with a first configuration and, where that
// finds no path, an optional second one (the route guide and the replan
// teacher plan with wide clearances and fall back to the planner driver's
// narrow ones). The second search is built on its first need, since most
// lots never need it. One per car; not thread-safe.
#pragma once

#include <memory>
#include <optional>

#include "plan/hybrid_astar.h"
#include "plan/planner_config.h"
#include "scenario/scenario.h"
#include "scenario/vehicle_params.h"

namespace parkrl {

class FallbackPlanner {
 public:
  // `alone_below_gap_margin_m` > 0: where the target is a parallel slot
  // whose free gap (plan/parallel_gap.h) is shorter than the car by less
  // than this, the fallback searches alone, without the first search.
  FallbackPlanner(const PlannerConfig& first, const std::optional<PlannerConfig>& fallback,
                  double alone_below_gap_margin_m = 0.0);
  ~FallbackPlanner();

  // A new episode on `scenario` (kept by reference until the next begin:
  // the fallback search is built from it on its first need); the planning
  // time starts again at 0.
  void begin(const Scenario& scenario, const VehicleParams& vehicle);
  // The first configuration's result if it found a path, else the fallback's
  // (or the first's failure, without a fallback); its expansions and time
  // are what both searches spent. Where the fallback searches alone, its result.
  PlanResult plan(const Pose2& start);
  // The first configuration's Reeds-Shepp shot alone (HybridAStar::shot).
  PlanResult shot(const Pose2& start);
  // Both searches' time since begin().
  double planning_time_s() const { return planning_time_s_; }

 private:
  PlannerConfig first_config_;
  std::optional<PlannerConfig> fallback_config_;
  double alone_below_gap_margin_m_ = 0.0;
  bool fallback_alone_ = false;  // this episode's, decided at begin()
  const Scenario* scenario_ = nullptr;
  VehicleParams vehicle_;
  std::unique_ptr<HybridAStar> first_, fallback_;
  double planning_time_s_ = 0.0;
};

}  // namespace parkrl
