// ScenarioSpec: how a lot is varied, as written in scenarios/*.yaml. Every
// field has its default here (Drake-style member initialisers); the YAML
// reader fills what the file gives and rejects anything else.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenario/parking_direction.h"
#include "sumo/occupancy_sim.h"

namespace parkrl {

// A closed interval to draw from uniformly; lo == hi is a constant.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool operator==(const Range&) const = default;
};

enum class OccupancySource { kNone, kRandom, kPattern, kSumo };
enum class TargetChoice { kAnyFree, kNearest, kId };
// kSlot: in front of the target slot on its axis, facing in (or away, to
// back in), `distance_m` out from the slot's aisle edge - the easy starts of
// a curriculum.
// kPath: on the planner's path from a lane start (drawn as kLane), with
// `path_remaining` of its length still to drive - a reverse curriculum from
// the slot's mouth out to the lane. Only generators that install the
// planner (plan/checked_generator.h) can place it.
enum class StartMode { kLane, kFixed, kMarker, kSlot, kPath };
enum class MilestoneMode { kAuto, kMarker, kFixed };
enum class TrafficSource { kNone, kSumo };

struct LotSource {
  std::string dir;                // a sumo_net/<lot>/ folder, or
  std::string net_file;           // explicit files
  std::string additional_file;
  // false: the lot's walls (parkrl.wall polys) are left out, its curbs and
  // pillars kept, its bounds the same: bays open at the back, as a street's
  // are, so that a parker learns to stop by the slot and not by the wall.
  bool walls = true;
  // false: its curbs (parkrl.curb polys) are left out too, the bounds the
  // same: a roadside row with nothing behind it, as SUMO's own street lots
  // have, so that a parker learns to stop by the slot and not by the curb.
  bool curbs = true;
};

struct SlotVariation {
  std::optional<Range> width_m;   // every slot's width; rows keep abutting
  std::optional<Range> length_m;  // every slot's length; aisle side fixed
  Range aisle_offset_m{0.0, 0.0}; // slots move away from their lane by this
};

struct OccupancySpec {
  OccupancySource source = OccupancySource::kRandom;
  double probability = 0.5;             // kRandom, unless count is given
  std::optional<Range> count;           // kRandom: an exact number of cars
  std::string pattern;                  // kPattern: 'X' occupied, '.' free, '?' random; slot order
  SumoDemand demand;                    // kSumo
};

struct ParkedCarSpec {
  Range length_m{4.3, 4.9};
  Range width_m{1.75, 1.95};
  double lateral_jitter_m = 0.15;       // uniform +-, inside the slot
  double longitudinal_jitter_m = 0.25;
  double heading_jitter_deg = 3.0;
  double flip_probability = 0.3;        // parked the other way round
};

struct ObstacleSpec {
  Range count{0.0, 0.0};                // pillars placed off the lanes
  Range size_m{0.4, 0.8};
};

struct TargetSpec {
  TargetChoice choice = TargetChoice::kAnyFree;
  std::string id;                       // kId
};

struct StartSpec {
  StartMode mode = StartMode::kLane;
  Range distance_m{6.0, 12.0};          // kLane: along the lane, upstream of the target; kSlot: out from the slot
  Range lateral_m{-0.3, 0.3};           // kLane: left of the lane centre; kSlot: left of the slot axis
  Pose2 pose;                           // kFixed (heading in rad)
  Range path_remaining{0.0, 1.0};       // kPath: the share of the path's length left to drive (1: the lane start)
  double position_noise_m = 0.0;        // all modes
  double heading_noise_deg = 0.0;       // all modes
};

struct MilestoneSpec {
  MilestoneMode mode = MilestoneMode::kAuto;
  Vec2 point_m = Vec2::Zero();          // kFixed
  double radius_m = 1.0;
};

// Reject scenarios the planner cannot solve (the oracle: Hybrid A* with
// `margin_m` clearance and at most `max_expansions` per scenario - a count,
// not a time, so that the same seed gives the same scenario on any machine;
// installed by plan/checked_generator.h), so that a success rate counts
// solvable problems.
struct FeasibilitySpec {
  bool require_path = false;
  double margin_m = 0.0;
  int max_expansions = 100000;
};

// Moving vehicles that SUMO drives along the lot's lanes while the car parks
// (docs/traffic.md). They do not see the car, so none comes from behind it
// in its own lane: those start ahead of it, the others enter at their
// lane's start. Sizes are drawn as the parked cars' are.
struct TrafficSpec {
  TrafficSource source = TrafficSource::kNone;
  Range vehicles{2.0, 6.0};       // how many, drawn per scenario
  Range departures_s{0.0, 20.0};  // when those entering at a lane's start depart
  Range speed_m_s{3.0, 8.0};      // desired speed; the lane's speed caps it
  double ahead_gap_m = 4.0;       // bumper gap ahead of the car for vehicles in its lane
  // Vehicles enter where a lane starts, at the lot's edge: none enters
  // closer than this to the car's start or its target, so that the car can
  // see it coming (it does not exist before it enters).
  double entry_clearance_m = 15.0;
  double horizon_s = 60.0;        // recorded from the reset; cover the episode
  double period_s = 0.1;          // between recorded poses (the env's control period)
  // true: its vehicles hold on their tracks while the car stands in their
  // way ahead (ScenarioTraffic::holds_for_car); false: pure replay.
  bool reactive = false;
  // Vehicles that pull out of a parked car's space, and vehicles that
  // drive in and take a free one, besides `vehicles` (docs/traffic.md,
  // "Parking manoeuvres"). Counts drawn per scenario; a manoeuvre with no
  // collision-free path is left out.
  bool parking_manoeuvres = false;
  Range leaving{1.0, 2.0};
  Range entering{1.0, 2.0};
  // Pedestrians that SUMO walks along the lot's lanes (docs/traffic.md,
  // "Pedestrians"): how many, drawn per scenario, and their walking speed.
  // Each starts at time 0 at a drawn point of one lane and walks to one of
  // its ends; none starts within pedestrian_clearance_m of the car's start
  // or its target (in the car's lane, of its front, walking away from it).
  Range pedestrians{0.0, 0.0};
  Range walking_speed_m_s{0.8, 1.5};
  double pedestrian_clearance_m = 5.0;
};

struct ScenarioSpec {
  std::string name;
  std::string file;                     // where it was read from (messages)
  // The line of every key the file gives ("occupancy.count" -> 12), so that
  // checks made after reading (the generator's) can name it.
  std::map<std::string, int> key_lines;
  // The line of `key` ("a.b"), else of its nearest enclosing key that the
  // file gives, else 0.
  int line_of(std::string key) const {
    for (;;) {
      if (const auto it = key_lines.find(key); it != key_lines.end()) return it->second;
      const size_t dot = key.rfind('.');
      if (dot == std::string::npos) return 0;
      key.resize(dot);
    }
  }
  LotSource lot;
  SlotVariation slots;
  OccupancySpec occupancy;
  ParkedCarSpec parked_cars;
  ObstacleSpec obstacles;
  TargetSpec target;
  StartSpec start;
  MilestoneSpec milestone;
  std::string vehicle = "passenger";    // vehicle preset
  std::string sensor = "rarlap";        // sensor preset
  ParkingDirection direction = ParkingDirection::kForward;
  int max_attempts = 100;               // redraws before "infeasible"
  FeasibilitySpec feasibility;
  TrafficSpec traffic;
};

const char* to_string(OccupancySource v);
const char* to_string(TargetChoice v);
const char* to_string(StartMode v);
const char* to_string(MilestoneMode v);
const char* to_string(TrafficSource v);

}  // namespace parkrl
