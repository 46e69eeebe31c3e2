#include "sumo/traffic_track.h"

#include <algorithm>
#include <cmath>

namespace parkrl {

const char* to_string(TrafficManoeuvre m) {
  switch (m) {
    case TrafficManoeuvre::kNone: return "none";
    case TrafficManoeuvre::kLeave: return "leave";
    case TrafficManoeuvre::kEnter: return "enter";
  }
  return "?";
}

namespace {

// The segment [k, k + 1] of the track that holds time_s, and where in it
// (0-1); k = -1 while the vehicle is absent. A one-pose track is present
// for one instant.
struct TrackPlace {
  long k = -1;
  double u = 0.0;
};

TrackPlace place(const TrafficVehicle& v, double period_s, double time_s) {
  const long n = static_cast<long>(v.poses.size());
  const double x = (time_s - v.start_s) / period_s;
  // A hair of slack at both ends: the sim's times are sums of step_s.
  constexpr double kSlack = 1e-9;
  if (n == 0 || x < -kSlack || x > static_cast<double>(n - 1) + kSlack) return {};
  if (n == 1) return {0, 0.0};
  const long k = std::clamp(static_cast<long>(std::floor(x)), 0L, n - 2);
  return {k, std::clamp(x - static_cast<double>(k), 0.0, 1.0)};
}

}  // namespace

std::optional<OrientedBox> traffic_box_at(const TrafficVehicle& v, double period_s, double time_s) {
  const TrackPlace p = place(v, period_s, time_s);
  if (p.k < 0) return std::nullopt;
  const Pose2& a = v.poses[p.k];
  const Pose2& b = v.poses.size() > 1 ? v.poses[p.k + 1] : a;
  const Vec2 centre = (1.0 - p.u) * a.position() + p.u * b.position();
  const double heading = a.heading_rad + p.u * wrap_angle_rad(b.heading_rad - a.heading_rad);
  return OrientedBox{centre, wrap_angle_rad(heading), v.length_m, v.width_m};
}

Vec2 traffic_velocity_at(const TrafficVehicle& v, double period_s, double time_s) {
  const TrackPlace p = place(v, period_s, time_s);
  if (p.k < 0 || v.poses.size() < 2) return Vec2::Zero();
  return (v.poses[p.k + 1].position() - v.poses[p.k].position()) / period_s;
}

bool has_pedestrians(const ScenarioTraffic& traffic) {
  return std::any_of(traffic.vehicles.begin(), traffic.vehicles.end(), [](const TrafficVehicle& v) { return v.pedestrian; });
}

}  // namespace parkrl
