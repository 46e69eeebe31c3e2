#include <string>
#include <unordered_map>

#include "core/error.h"
#include "sumo/input_limits.h"
#include "sumo/readers.h"

#include "xml_util.h"

namespace parkrl {

std::vector<LaneSpec> read_net_lanes(const std::string& xml, const std::string& file) {
  const sumo_xml::Document doc(xml, file);
  const pugi::xml_node net = doc.doc().child("net");
  if (!net) throw_input_error(file, 1, "not a SUMO network: no <net> element");
  std::vector<LaneSpec> lanes;
  // SUMO refuses a network with a repeated id; so does parkrl, naming both lines.
  std::unordered_map<std::string, int> edge_lines, lane_lines;
  auto unique = [&](std::unordered_map<std::string, int>& seen, const pugi::xml_node& node, const std::string& id,
                    const char* what) {
    const auto [it, fresh] = seen.emplace(id, doc.line_of(node));
    if (!fresh) doc.fail(node, std::string(what) + " id '" + id + "' given twice, first on line " + std::to_string(it->second));
  };
  for (const pugi::xml_node& edge : net.children("edge")) {
    const std::string edge_id = doc.required(edge, "id");
    unique(edge_lines, edge, edge_id, "edge");
    if (std::string(edge.attribute("function").value()) == "internal") continue;
    for (const pugi::xml_node& lane : edge.children("lane")) {
      LaneSpec spec;
      spec.id = doc.required(lane, "id");
      spec.edge_id = edge_id;
      // SUMO_const_laneWidth = 3.2 m is SUMO's default lane width.
      spec.width_m = doc.number(lane, "width", 3.2);
      unique(lane_lines, lane, spec.id, "lane");
      if (spec.width_m <= 0.0 || spec.width_m > sumo_limits::kMaxSizeM) {
        doc.fail(lane, "lane '" + spec.id + "': width must be in (0, 50] m (docs/input_limits.md)");
      }
      spec.speed_m_s = doc.number(lane, "speed", 13.89);
      spec.shape_m = doc.shape(lane, "shape");
      spec.length_m = doc.number(lane, "length", polyline_length_m(spec.shape_m));
      if (spec.length_m <= 0.0) doc.fail(lane, "lane '" + spec.id + "' has length " + std::to_string(spec.length_m));
      lanes.push_back(std::move(spec));
    }
  }
  if (lanes.empty()) throw_input_error(file, 0, "the network has no lanes");
  return lanes;
}

}  // namespace parkrl
