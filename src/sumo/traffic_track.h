// Moving traffic of a lot: vehicles whose motion SUMO simulated before the
// episode (docs/traffic.md). They replay their recorded tracks and do not
// react to the car; plain values, like the rest of a Scenario.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace parkrl {

// What a vehicle does besides driving a lane: nothing, pull out of a
// parked space (it stands there from time 0, then drives out onto the lane
// where SUMO takes it on), or drive in from the lane and take a free space
// (it stands there to the end of its track). docs/traffic.md, "Parking
// manoeuvres".
enum class TrafficManoeuvre { kNone, kLeave, kEnter };
const char* to_string(TrafficManoeuvre m);

// One vehicle, or one pedestrian: its body-centre poses every
// ScenarioTraffic::period_s from start_s (seconds after the episode's
// reset). Before start_s and after its last pose it is not in the lot (not
// yet departed, or arrived).
struct TrafficVehicle {
  std::string id;
  double length_m = 4.6;
  double width_m = 1.85;
  // A pedestrian: SUMO walked it along edge_id from depart_pos_m to
  // walk_to_pos_m at up to max_speed_m_s (the stop fields unused). The
  // world treats it as any moving box; images draw it apart.
  bool pedestrian = false;
  double walk_to_pos_m = 0.0;
  // How SUMO was asked to drive it, so that an export replays it: its
  // edge, departure time and position (front bumper, along the lane),
  // whether it departs standing, its stop (front bumper along the lane,
  // and for how long; stop_pos_m < 0: none) and desired speed
  // (TrafficDeparture, sumo/traffic_sim.h).
  std::string edge_id;
  double depart_s = 0.0;
  double depart_pos_m = 0.0;
  bool depart_standing = false;
  double stop_pos_m = -1.0;
  double stop_s = 0.0;
  double max_speed_m_s = 0.0;
  double start_s = 0.0;
  std::vector<Pose2> poses;
  // A parking manoeuvre: the space's slot id, and the time span (s after
  // the reset) of the path between the lane and the space, which parkrl
  // plans (SUMO puts a parking car into its space at once). Leaving: SUMO
  // drove the track after manoeuvre_end_s; entering: up to
  // manoeuvre_start_s, where it stops beside the space.
  TrafficManoeuvre manoeuvre = TrafficManoeuvre::kNone;
  std::string slot_id;
  double manoeuvre_start_s = 0.0;
  double manoeuvre_end_s = 0.0;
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

// Whether any of its tracks is a pedestrian's.
bool has_pedestrians(const ScenarioTraffic& traffic);

}  // namespace parkrl
