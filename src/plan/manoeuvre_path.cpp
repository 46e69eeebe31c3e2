#include "plan/manoeuvre_path.h"

#include "plan/hybrid_astar.h"
#include "scenario/vehicle_presets.h"

namespace parkrl {

ManoeuvrePath planner_manoeuvre_path() {
  return [](const Scenario& sc, const ManoeuvreQuery& q) -> ManoeuvreFound {
    if (q.lane_poses.empty()) return {};
    Scenario into = sc;  // the other car's problem: its space is the target
    into.target.box = q.space;
    into.target.goal_headings_rad = q.headings_rad;
    VehicleParams car = vehicle_preset("passenger", sc.spec_name);
    car.length_m = q.length_m;
    car.width_m = q.width_m;
    const HybridAStar planner(into, car, PlannerConfig{});
    for (size_t i = 0; i < q.lane_poses.size(); ++i) {
      if (!planner.pose_free(q.lane_poses[i])) continue;
      const PlanResult r = planner.shot(q.lane_poses[i]);
      if (!r.found || r.path.poses.size() < 2) continue;
      ManoeuvreFound f{static_cast<int>(i), {}};
      f.path.reserve(r.path.poses.size() - 1);
      for (size_t k = 1; k < r.path.poses.size(); ++k) f.path.push_back({r.path.poses[k].pose, r.path.poses[k].gear});
      return f;
    }
    return {};
  };
}

}  // namespace parkrl
