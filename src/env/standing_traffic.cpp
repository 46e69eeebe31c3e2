#include "env/standing_traffic.h"

#include <algorithm>

namespace parkrl {

bool stands(const TrafficNow& vehicle) {
  constexpr double kStandingM_S = 0.05;
  return vehicle.velocity_m_s.norm() < kStandingM_S;
}

Scenario with_standing_traffic(const Scenario& scenario, const std::vector<TrafficNow>& traffic, StandingIn where) {
  Scenario out = scenario;
  out.traffic = {};  // the route planner reads the statics alone
  for (size_t i = 0; i < traffic.size(); ++i) {
    if (!traffic[i].present || !stands(traffic[i])) continue;
    const Vec2 c = traffic[i].box.centre_m;
    const bool in_a_space = std::any_of(scenario.slots.begin(), scenario.slots.end(),
                                        [&](const ScenarioSlot& s) { return s.box.contains(c); });
    if (where == StandingIn::kSpaces && !in_a_space) continue;
    out.statics.push_back({"standing:" + scenario.traffic.vehicles[i].id, StaticKind::kParkedCar, traffic[i].box});
  }
  return out;
}

const Scenario& scenario_to_plan_on(const Scenario& scenario, const std::vector<TrafficNow>& traffic,
                                    Scenario* storage) {
  if (scenario.traffic.empty()) return scenario;
  *storage = with_standing_traffic(scenario, traffic);
  return *storage;
}

}  // namespace parkrl
