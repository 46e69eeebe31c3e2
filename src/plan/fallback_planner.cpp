#include "plan/fallback_planner.h"

#include <stdexcept>

namespace parkrl {

FallbackPlanner::FallbackPlanner(const PlannerConfig& first, const std::optional<PlannerConfig>& fallback)
    : first_config_(first), fallback_config_(fallback) {}

FallbackPlanner::~FallbackPlanner() = default;

void FallbackPlanner::begin(const Scenario& scenario, const VehicleParams& vehicle) {
  scenario_ = &scenario;
  vehicle_ = vehicle;
  first_ = std::make_unique<HybridAStar>(scenario, vehicle, first_config_);
  fallback_.reset();
  planning_time_s_ = 0.0;
}

PlanResult FallbackPlanner::plan(const Pose2& start) {
  if (!first_) throw std::logic_error("FallbackPlanner::plan before begin");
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
