// Readers of SUMO files into parkrl's LotSpec pieces. Each takes the text and
// a name for messages (tests need no files); errors are InputError
// "file:line: <element>: what". Thread-safe (no shared state).
#pragma once

#include <string>
#include <vector>

#include "sumo/lot.h"

namespace parkrl {

// Lanes of a .net.xml, internal edges skipped.
std::vector<LaneSpec> read_net_lanes(const std::string& xml, const std::string& file);

// The raw content of an additional file before placement on lanes.
struct RawSpace {
  Vec2 position_m = Vec2::Zero();  // SUMO's x, y: the front of the parked car
  double angle_deg = 0.0;          // SUMO's space angle
  double width_m = 0.0;
  double length_m = 0.0;
  std::string name;
  int line = 0;
};
struct RawPoly {
  std::string id;
  std::string type;
  Polyline shape_m;
  int line = 0;
};
struct AdditionalContent {
  std::vector<ParkingAreaSpec> areas;
  std::vector<std::vector<RawSpace>> spaces;  // per area
  std::vector<RawPoly> polys;
  std::vector<MarkerSpec> markers;
};
AdditionalContent read_additional(const std::string& xml, const std::string& file);

// Places every slot (roadside and <space>), turns polys into static boxes and
// checks references. Throws InputError naming `additional_file` and the line.
LotSpec build_lot(std::string name, std::vector<LaneSpec> lanes, const AdditionalContent& additional,
                  const std::string& additional_file);

// Reads `<dir>/<name>.net.xml` and `<dir>/<name>.add.xml` (or explicit paths).
LotSpec load_lot(const std::string& net_file, const std::string& additional_file);
LotSpec load_lot_dir(const std::string& dir);

}  // namespace parkrl
