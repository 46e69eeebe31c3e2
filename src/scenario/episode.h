// Episode: what a car did in one scenario, step by step - the input of the
// renderer and of the metrics. Plain data; JSON/CSV in scenario/episode_json.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenario/ray_layout.h"

namespace parkrl {

struct EpisodeStep {
  double time_s = 0.0;
  Pose2 pose;               // body centre, ground frame
  double speed_m_s = 0.0;   // signed
  double steer_rad = 0.0;
  int gear = 1;             // +1 forward, -1 reverse
  std::vector<double> action;
  double reward = 0.0;
  double min_range_m = 0.0; // the nearest ray reading
  double clearance_m = 0.0; // car footprint to the nearest static (0 on contact)
  std::vector<double> ranges_m;  // every ray's reading (Episode::rays says where they point)
  // Reactive traffic (ScenarioTraffic::holds_for_car): each vehicle's track
  // time (TrafficNow::track_time_s); empty otherwise, where it is time_s.
  std::vector<double> traffic_track_s;
};

enum class EpisodeOutcome { kRunning, kSuccess, kCollision, kOutOfBounds, kTimeout };
const char* to_string(EpisodeOutcome v);

struct Episode {
  uint64_t scenario_seed = 0;
  std::string spec_name;
  EpisodeOutcome outcome = EpisodeOutcome::kRunning;
  double episode_return = 0.0;
  double final_position_error_m = 0.0;
  double final_heading_error_deg = 0.0;
  bool parked = false;           // the strict criterion at the end
  bool trigger_touched = false;  // the paper's criterion at the end
  bool milestone_reached = false;
  // The scenario had moving traffic, and the collision that ended the
  // episode (if one did) was with one of its vehicles.
  bool with_traffic = false;
  bool collision_moving = false;
  // ... and among its traffic were pedestrians, and that collision was
  // with one of them.
  bool with_pedestrians = false;
  bool collision_pedestrian = false;
  RayLayout rays;                  // the sensor that produced EpisodeStep::ranges_m
  std::vector<EpisodeStep> steps;  // steps[0] is the start pose (no action, reward 0)
};

}  // namespace parkrl
