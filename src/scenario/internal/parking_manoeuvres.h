// Traffic that parks and unparks (docs/traffic.md, "Parking manoeuvres").
// SUMO drives a manoeuvring vehicle's lane part. SUMO parks a car by
// putting it into its space at once, so the path between the lane and the
// space is parkrl's: one that the planner finds clear of the statics
// (ManoeuvrePath, plan/manoeuvre_path.h), driven at a walking pace. Internal to src/scenario: the
// generator's traffic stage.
#pragma once

#include <string>
#include <vector>

#include "core/rng.h"
#include "scenario/generator.h"
#include "scenario/scenario.h"
#include "scenario/spec.h"
#include "sumo/traffic_sim.h"

namespace parkrl {

struct PlannedManoeuvre {
  TrafficManoeuvre kind = TrafficManoeuvre::kNone;
  size_t departure = 0;  // its SUMO departure's index (SUMO's vehicle "traffic<departure>")
  std::string slot_id;   // its space's slot
  Pose2 space_pose;      // body centre in the space (leaving: where it stands first)
  Pose2 lane_pose;       // body centre where it joins (leaving) or leaves (entering) the lane
  double leave_s = 0.0;  // leaving: when it starts to pull out
  std::vector<Pose2> path;  // one pose per traffic period after the path's start, its end included
};

// Appends to `departures` the SUMO departures of spec.leaving cars that
// pull out of parked cars' spaces and of spec.entering cars that take free
// ones, and returns their manoeuvres. A leaving car is the parked car of
// its space (its size); it stands there until a time drawn from
// departures_s, then drives out onto the space's lane, where SUMO takes
// it on from standing. An entering car enters its lane at the lane's start
// as other traffic does (not in the car's own lane, not within
// entry_clearance_m of the car's start or target), stops beside its space
// and drives in. A manoeuvre is left out when no path found is clear of the
// statics, of the car's start footprint and of its target slot (0.3 m), or
// when a leaving car would join the car's own lane behind the car.
std::vector<PlannedManoeuvre> draw_parking_manoeuvres(const Scenario& sc, const TrafficSpec& spec,
                                                      const ParkedCarSpec& cars, const ManoeuvrePath& find_path,
                                                      Rng& rng, std::vector<TrafficDeparture>* departures);

// Joins each manoeuvre to its SUMO track in `traffic` (ids "traffic<i>"),
// so that its track runs from time 0 (leaving) or its entry (entering) to
// spec.horizon_s. A vehicle whose SUMO part is missing (SUMO did not insert
// it) or not where its path meets it is dropped; a leaving car then stays
// parked (its static is not removed).
void join_parking_manoeuvres(const std::vector<PlannedManoeuvre>& manoeuvres, const TrafficSpec& spec,
                             ScenarioTraffic* traffic);

// Removes from sc.statics the parked cars of the spaces that sc.traffic's
// leaving vehicles pull out of: they are traffic now.
void remove_leaving_cars(Scenario& sc);

}  // namespace parkrl
