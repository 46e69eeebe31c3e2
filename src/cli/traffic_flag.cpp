#include "cli/traffic_flag.h"

#include <vector>

#include "cli/key_value_flag.h"

namespace parkrl {

namespace {

using TrafficKey = SettingKey<PlannerDriverConfig>;

const std::vector<TrafficKey>& traffic_keys() {
  static const std::vector<TrafficKey> keys = {
      {{"horizon_s", 0.5, 60.0}, [](PlannerDriverConfig& c, double v) { c.traffic_yield.horizon_s = v; }},
      {{"standing_horizon_s", 0.5, 60.0}, [](PlannerDriverConfig& c, double v) { c.traffic_yield.standing_horizon_s = v; }},
      {{"clearance_m", 0.0, 2.0}, [](PlannerDriverConfig& c, double v) { c.traffic_yield.clearance_m = v; }},
      {{"through_cusps", 0, 1, true}, [](PlannerDriverConfig& c, double v) { c.traffic_yield.through_cusps = v != 0.0; }},
      {{"cusp_pause_s", 0.0, 10.0}, [](PlannerDriverConfig& c, double v) { c.traffic_yield.cusp_pause_s = v; }},
      {{"escape", 0, 1, true}, [](PlannerDriverConfig& c, double v) { c.escape_traffic = v != 0.0; }},
      {{"escape_margin_m", 0.0, 1.0}, [](PlannerDriverConfig& c, double v) { c.traffic_escape.statics_margin_m = v; }},
      {{"blocked_replans", 0, 10, true}, [](PlannerDriverConfig& c, double v) { c.max_blocked_replans = static_cast<int>(v); }},
      {{"blocked_replan_after_s", 0.5, 60.0}, [](PlannerDriverConfig& c, double v) { c.blocked_replan_after_s = v; }},
  };
  return keys;
}

}  // namespace

std::string traffic_flag_keys() { return describe_keys(number_keys_of(traffic_keys())); }

PlannerDriverConfig parse_traffic_flag(const std::string& text, PlannerDriverConfig base) {
  return apply_key_values("--traffic", text, traffic_keys(), base);
}

}  // namespace parkrl
