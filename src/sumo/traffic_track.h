// Moving traffic of a lot: vehicles whose motion SUMO simulated before the
// episode (docs/traffic.md). They replay their recorded tracks and do not
// react to the car; plain values, like the rest of a Scenario.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace parkrl {

// One vehicle: its body-centre poses every ScenarioTraffic::period_s from
// start_s (seconds after the episode's reset). Before start_s and after
// its last pose it is not in the lot (not yet departed, or arrived).
struct TrafficVehicle {
  std::string id;
  double length_m = 4.6;
  double width_m = 1.85;
  // How SUMO was asked to drive it, so that an export replays it: its
  // edge, departure time and position (front bumper, along the lane) and
  // desired speed (TrafficDeparture, sumo/traffic_sim.h).
  std::string edge_id;
  double depart_s = 0.0;
  double depart_pos_m = 0.0;
  double max_speed_m_s = 0.0;
  double start_s = 0.0;
  std::vector<Pose2> poses;
  bool operator==(const TrafficVehicle&) const = default;
};

struct ScenarioTraffic {
  double period_s = 0.1;  // between recorded poses
  // Reactive replay: a vehicle holds on its track while the car (or a
  // held vehicle) stands in its way ahead, and drives on from there when
  // the way is free (World; docs/traffic.md). False: pure replay.
  bool holds_for_car = false;
  std::vector<TrafficVehicle> vehicles;
  bool empty() const { return vehicles.empty(); }
  bool operator==(const ScenarioTraffic&) const = default;
};

// The vehicle's footprint at time_s, interpolated linearly between its
// recorded poses (heading the short way round); none while it is absent.
std::optional<OrientedBox> traffic_box_at(const TrafficVehicle& vehicle, double period_s, double time_s);
// Its velocity (ground frame) at time_s, from the recorded poses; zero while absent.
Vec2 traffic_velocity_at(const TrafficVehicle& vehicle, double period_s, double time_s);

}  // namespace parkrl
