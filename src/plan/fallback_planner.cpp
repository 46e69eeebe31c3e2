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
  PlanResult p = first_->plan(start);
  planning_time_s_ += p.time_s;
  if (p.found || !fallback_config_) return p;
  if (!fallback_) fallback_ = std::make_unique<HybridAStar>(*scenario_, vehicle_, *fallback_config_);
  p = fallback_->plan(start);
  planning_time_s_ += p.time_s;
  return p;
}

PlanResult FallbackPlanner::shot(const Pose2& start) {
  if (!first_) throw std::logic_error("FallbackPlanner::shot before begin");
  PlanResult p = first_->shot(start);
  planning_time_s_ += p.time_s;
  return p;
}

}  // namespace parkrl
