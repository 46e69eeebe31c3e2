// What the planner returns: a path of body-centre poses with gears, or the
// plain fact that none was found, with what the search spent either way.
// Plain values.
#pragma once

#include <string>
#include <vector>

#include "plan/reeds_shepp.h"

namespace parkrl {

struct PlannedPath {
  std::vector<GearPose> poses;  // body centre, ground frame, path_step_m apart; poses[0] is the start
  double length_m = 0.0;
  int cusps = 0;                // gear changes along the path
  int goal = 0;                 // which of the target's goal headings it reaches
};

struct PlanResult {
  bool found = false;
  PlannedPath path;
  int expansions = 0;
  double time_s = 0.0;
  double shot_length_m = 0.0;   // the final Reeds-Shepp shot's part of the length
  std::string why_not;          // "no path" reason: limits reached, goal unreachable, ...
};

// Gear changes and length of a pose sequence.
int count_cusps(const std::vector<GearPose>& poses);
double path_length_m(const std::vector<GearPose>& poses);

}  // namespace parkrl
