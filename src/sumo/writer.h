// Writes parkrl lots back as SUMO files. The inputs are plain SUMO-level
// values (src/scenario converts a Scenario into them), so this module knows
// nothing of scenarios. Thread-safe.
#pragma once

#include <string>
#include <vector>

#include "sumo/lot.h"

namespace parkrl {

// One parkingArea holding exactly one space, so that each parked vehicle
// stands in its own space at its own pose.
struct ExportSpace {
  std::string area_id;
  std::string lane_id;
  double lane_length_m = 0.0;
  OrientedBox footprint;  // the car's footprint (SUMO's front at one end)
  std::string name;
};

struct ExportVehicle {
  std::string id;
  std::string area_id;
  std::string edge_id;
  double length_m = 4.5;
  double width_m = 1.8;
};

// A moving vehicle, departing as it did in parkrl's SUMO run
// (sumo/traffic_sim.h), `depart_s` shifted to the export's timeline: at
// the lane's speed or standing, and with stop_pos_m >= 0 stopping there
// (on the edge's first lane) for stop_s, then arriving there.
struct ExportTraffic {
  std::string id;
  std::string edge_id;
  double depart_s = 0.0;
  double depart_pos_m = 0.0;
  double length_m = 4.6;
  double width_m = 1.85;
  double max_speed_m_s = 8.0;
  bool depart_standing = false;
  double stop_pos_m = -1.0;
  double stop_s = 0.0;
  // A pedestrian: a <person> that walks edge_id from depart_pos_m to
  // walk_to_pos_m (depart_standing and the stop unused).
  bool pedestrian = false;
  double walk_to_pos_m = 0.0;
};

struct SumoExport {
  std::vector<ExportSpace> spaces;
  std::vector<StaticBox> statics;
  std::vector<MarkerSpec> markers;
  std::vector<ExportVehicle> vehicles;
  std::vector<ExportTraffic> traffic;  // in departure order
};

// The time settings of a .sumocfg: its end, and for traffic, the step
// length it was recorded at and its dropped late departures.
struct SumoTimes {
  double end_s = 0.0;
  double step_length_s = 0.0;  // 0: SUMO's default (1 s), not written
  bool drop_late_departures = false;
  bool steady_pedestrians = false;  // pedestrians without the striping model's random dawdling
};

std::string additional_xml(const SumoExport& lot);
std::string routes_xml(const SumoExport& lot);
// A .sumocfg that loads the three files for the given time.
std::string sumocfg_xml(const std::string& net_file, const std::string& additional_file, const std::string& routes_file,
                        const SumoTimes& times);

// Number text as SUMO files carry it: fixed, trailing zeros trimmed.
std::string sumo_number(double value);

}  // namespace parkrl
