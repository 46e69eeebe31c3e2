// Writes a Scenario back as SUMO files that `sumo` loads: the lot's network
// (copied), an additional file with one single-space parkingArea per slot
// (parked cars' spaces at the cars' exact poses), walls and pillars as
// polygons, start and milestone as POIs, and a route file whose vehicles
// park in their spaces. The additional file reads back as a parkrl lot.
// Moving traffic follows once the parked cars stand, at
// traffic_start_s(scenario), with the drivers and step length of parkrl's
// own run, so that `sumo` drives it along the same tracks (docs/traffic.md).
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace parkrl {

struct SumoFiles {
  std::string net;         // file names inside the folder
  std::string additional;
  std::string routes;
  std::string config;
};

// The time of the exported run at which the scenario's traffic time 0 falls:
// after every parked car's arrival, a whole second.
double traffic_start_s(const Scenario& scenario);

// Writes <dir>/<stem>.{net,add,rou}.xml and <stem>.sumocfg; `dir` must exist.
SumoFiles export_scenario_to_sumo(const Scenario& scenario, const std::string& dir, const std::string& stem);

}  // namespace parkrl
