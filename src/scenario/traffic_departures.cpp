#include "traffic_departures.h"

#include <cmath>

#include "range_draw.h"

namespace parkrl {

// SUMO's lane positions run over its lane length, which may differ from the
// drawn shape's (LaneSpec::geometry_factor).
double to_sumo_pos_m(const ScenarioLane& lane, double s_m) {
  const double shape_m = polyline_length_m(lane.shape_m);
  return shape_m > 0.0 && lane.length_m > 0.0 ? s_m * lane.length_m / shape_m : s_m;
}

bool enters_clear_of_car(const Scenario& sc, const ScenarioLane& lane, double length_m, double clearance_m) {
  const Vec2 entry = polyline_point_at(lane.shape_m, 0.5 * length_m);
  return (entry - sc.start.position()).norm() >= clearance_m && (entry - sc.target.box.centre_m).norm() >= clearance_m;
}

const ScenarioLane* start_lane(const Scenario& sc) {
  const Vec2 p = sc.start.position();
  const Vec2 heading = heading_dir(sc.start.heading_rad);
  const ScenarioLane* best = nullptr;
  double best_d = INFINITY;
  for (const ScenarioLane& lane : sc.lanes) {
    const PolylineProjection proj = polyline_project(lane.shape_m, p);
    if (proj.distance_m > 0.5 * lane.width_m || proj.distance_m >= best_d) continue;
    if (polyline_dir_at(lane.shape_m, proj.s_m).dot(heading) <= 0.0) continue;
    best = &lane;
    best_d = proj.distance_m;
  }
  return best;
}

std::vector<TrafficDeparture> draw_traffic_departures(const Scenario& sc, const TrafficSpec& spec,
                                                      const ParkedCarSpec& cars, Rng& rng) {
  std::vector<TrafficDeparture> out;
  if (sc.lanes.empty()) return out;
  const ScenarioLane* own = start_lane(sc);
  const double car_front_s_m =
      own ? polyline_project(own->shape_m, sc.start.position()).s_m + 0.5 * sc.vehicle.length_m : 0.0;
  const int n = static_cast<int>(std::lround(draw(spec.vehicles, rng)));
  for (int i = 0; i < n; ++i) {
    // Every draw is made whatever the lane, so that one vehicle's lane
    // does not shift the next one's numbers.
    const ScenarioLane& lane = sc.lanes[rng.uniform_index(sc.lanes.size())];
    TrafficDeparture d;
    d.edge_id = lane.edge_id;
    d.length_m = draw(cars.length_m, rng);
    d.width_m = draw(cars.width_m, rng);
    d.max_speed_m_s = draw(spec.speed_m_s, rng);
    const double when_s = draw(spec.departures_s, rng);
    const double where_u = rng.uniform01();
    if (&lane == own) {
      // Its rear bumper ahead_gap_m or more beyond the car's front.
      const double first_m = car_front_s_m + spec.ahead_gap_m + d.length_m;
      const double last_m = polyline_length_m(lane.shape_m);
      if (first_m > last_m) continue;
      d.depart_s = 0.0;
      d.depart_pos_m = to_sumo_pos_m(lane, first_m + where_u * (last_m - first_m));
    } else {
      if (!enters_clear_of_car(sc, lane, d.length_m, spec.entry_clearance_m)) continue;
      d.depart_s = when_s;
      d.depart_pos_m = to_sumo_pos_m(lane, d.length_m);  // fully on the lane at its start
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace parkrl
