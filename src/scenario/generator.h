// The seeded scenario generator: generate(lot, spec, seed) -> Scenario.
// A ScenarioGenerator loads the lot and checks the spec against it once
// (and runs SUMO once for SUMO occupancy); generate() is then const and
// thread-safe, and the same seed gives the same Scenario.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/spec.h"
#include "sumo/lot.h"
#include "sumo/occupancy_sim.h"

namespace parkrl {

// A check of a finished scenario: "" accepts it, anything else is the reason
// to redraw (the planner oracle of spec.feasibility; thread-safe).
using ScenarioCheck = std::function<std::string(const Scenario&)>;
// Moves a finished scenario's start onto the planner's path from its lane
// start, `remaining` (0-1) of the path's length short of the goal; "" when
// placed, else why not (start.mode path; thread-safe).
using PathStart = std::function<std::string(Scenario&, double remaining)>;
// One pose of a manoeuvre's path: the body centre and the gear that reaches it.
struct ManoeuvrePose {
  Pose2 centre;
  int gear = 1;  // +1 forward, -1 reverse
};
// A car of length_m x width_m that drives from one of `lane_poses` (body
// centres, world frame; in the order of preference) into `space`, parked
// at one of `headings_rad`.
struct ManoeuvreQuery {
  double length_m = 4.6;
  double width_m = 1.9;
  OrientedBox space;
  std::vector<double> headings_rad;
  std::vector<Pose2> lane_poses;
};
// The path found: from lane_poses[lane_pose] (excluded) into the space (its
// end included), poses at most 0.1 m apart; lane_pose -1 when none is.
struct ManoeuvreFound {
  int lane_pose = -1;
  std::vector<ManoeuvrePose> path;
};
// Finds the paths of traffic.parking_manoeuvres, clear of the scenario's
// statics (thread-safe; plan/manoeuvre_path.h).
using ManoeuvrePath = std::function<ManoeuvreFound(const Scenario&, const ManoeuvreQuery&)>;

class ScenarioGenerator {
 public:
  // Loads the spec's lot. `occupancy_seed` seeds the SUMO run when the spec
  // asks for SUMO occupancy. Throws InputError for a spec the lot cannot meet.
  // `check` is the feasibility oracle that spec.feasibility.require_path needs.
  // `path_start` places the starts that start.mode path asks for, and
  // `manoeuvre_path` finds the paths of traffic.parking_manoeuvres.
  explicit ScenarioGenerator(ScenarioSpec spec, uint64_t occupancy_seed = 1, ScenarioCheck check = {},
                             PathStart path_start = {}, ManoeuvrePath manoeuvre_path = {});
  ScenarioGenerator(LotSpec lot, ScenarioSpec spec, uint64_t occupancy_seed = 1, ScenarioCheck check = {},
                    PathStart path_start = {}, ManoeuvrePath manoeuvre_path = {});

  // Redraws up to spec.max_attempts times until the scenario is feasible
  // (free target, start clear of obstacles, and the check's approval when
  // the spec requires a path); else InputError with the reason.
  Scenario generate(uint64_t seed) const;
  // Scenarios the check rejected so far (for the share of impossible problems).
  long rejected_by_check() const { return rejected_.load(); }
  long accepted() const { return accepted_.load(); }

  const LotSpec& lot() const { return lot_; }
  const ScenarioSpec& spec() const { return spec_; }
  const std::vector<OccupancySnapshot>& sumo_snapshots() const { return snapshots_; }

 private:
  void check_spec() const;

  LotSpec lot_;
  ScenarioSpec spec_;
  VehicleDims vehicle_;
  std::vector<OccupancySnapshot> snapshots_;
  ScenarioCheck check_;
  PathStart path_start_;
  ManoeuvrePath manoeuvre_path_;
  mutable std::atomic<long> rejected_{0};
  mutable std::atomic<long> accepted_{0};
};

// Loads a lot as a spec names it.
LotSpec load_spec_lot(const ScenarioSpec& spec);

}  // namespace parkrl
