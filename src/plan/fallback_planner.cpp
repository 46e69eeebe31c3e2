#include "plan/fallback_planner.h"

#include <stdexcept>

#include "plan/parallel_gap.h"

namespace parkrl {

FallbackPlanner::FallbackPlanner(const PlannerConfig& first, const std::optional<PlannerConfig>& fallback,
                                 double alone_below_gap_margin_m)
    : first_config_(first), fallback_config_(fallback), alone_below_gap_margin_m_(alone_below_gap_margin_m) {}

FallbackPlanner::~FallbackPlanner() = default;

void FallbackPlanner::begin(const Scenario& scenario, const VehicleParams& vehicle) {
  scenario_ = &scenario;
  vehicle_ = vehicle;
  first_ = std::make_unique<HybridAStar>(scenario, vehicle, first_config_);
  fallback_.reset();
  planning_time_s_ = 0.0;
  fallback_alone_ = fallback_config_ && alone_below_gap_margin_m_ > 0.0 &&
                    parallel_gap_m(scenario) < vehicle.length_m + alone_below_gap_margin_m_;
}

PlanResult FallbackPlanner::plan(const Pose2& start) {
  if (!first_) throw std::logic_error("FallbackPlanner::plan before begin");
  if (fallback_alone_) {
    if (!fallback_) fallback_ = std::make_unique<HybridAStar>(*scenario_, vehicle_, *fallback_config_);
    PlanResult p = fallback_->plan(start);
    planning_time_s_ += p.time_s;
    return p;
  }
  const PlanResult first = first_->plan(start);
  planning_time_s_ += first.time_s;
  if (first.found || !fallback_config_) return first;
  if (!fallback_) fallback_ = std::make_unique<HybridAStar>(*scenario_, vehicle_, *fallback_config_);
  PlanResult p = fallback_->plan(start);
  planning_time_s_ += p.time_s;
  p.expansions += first.expansions;
  p.time_s += first.time_s;
  return p;
}

PlanResult FallbackPlanner::shot(const Pose2& start) {
  if (!first_) throw std::logic_error("FallbackPlanner::shot before begin");
  PlanResult p = first_->shot(start);
  planning_time_s_ += p.time_s;
  return p;
}

}  // namespace parkrl
