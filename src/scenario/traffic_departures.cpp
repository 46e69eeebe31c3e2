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

namespace {

// How far along `own` (the car's start lane, or none) the car's front stands.
double car_front_along_m(const Scenario& sc, const ScenarioLane* own) {
  return own ? polyline_project(own->shape_m, sc.start.position()).s_m + 0.5 * sc.vehicle.length_m : 0.0;
}

}  // namespace

std::vector<TrafficDeparture> draw_traffic_departures(const Scenario& sc, const TrafficSpec& spec,
                                                      const ParkedCarSpec& cars, Rng& rng) {
  std::vector<TrafficDeparture> out;
  if (sc.lanes.empty()) return out;
  const ScenarioLane* own = start_lane(sc);
  const double car_front_s_m = car_front_along_m(sc, own);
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

void append_pedestrian_departures(const Scenario& sc, const TrafficSpec& spec, Rng& rng,
                                  std::vector<TrafficDeparture>* out) {
  constexpr double kLengthM = 0.5;
  constexpr double kWidthM = 0.6;
  if (sc.lanes.empty() || spec.pedestrians.hi <= 0.0) return;
  const ScenarioLane* own = start_lane(sc);
  const double car_front_s_m = car_front_along_m(sc, own);
  const int n = static_cast<int>(std::lround(draw(spec.pedestrians, rng)));
  for (int i = 0; i < n; ++i) {
    // Every draw is made whatever the lane, as for the vehicles.
    const ScenarioLane& lane = sc.lanes[rng.uniform_index(sc.lanes.size())];
    const double speed_m_s = draw(spec.walking_speed_m_s, rng);
    const double where_u = rng.uniform01();
    const bool forwards = rng.bernoulli(0.5);
    const double lane_m = polyline_length_m(lane.shape_m);
    double from_m = 0.0;
    double to_m = 0.0;
    if (&lane == own) {
      const double first_m = car_front_s_m + spec.pedestrian_clearance_m + 0.5 * kLengthM;
      if (first_m >= lane_m) continue;
      from_m = first_m + where_u * (lane_m - first_m);
      to_m = lane_m;
    } else {
      from_m = where_u * lane_m;
      const Vec2 at = polyline_point_at(lane.shape_m, from_m);
      if ((at - sc.start.position()).norm() < spec.pedestrian_clearance_m ||
          (at - sc.target.box.centre_m).norm() < spec.pedestrian_clearance_m) {
        continue;
      }
      to_m = forwards ? lane_m : 0.0;
    }
    TrafficDeparture d;
    d.pedestrian = true;
    d.edge_id = lane.edge_id;
    d.length_m = kLengthM;
    d.width_m = kWidthM;
    d.max_speed_m_s = speed_m_s;
    d.depart_s = 0.0;
    d.depart_pos_m = to_sumo_pos_m(lane, from_m);
    d.walk_to_pos_m = to_sumo_pos_m(lane, to_m);
    out->push_back(d);
  }
}

}  // namespace parkrl
