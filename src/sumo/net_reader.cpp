#include <string>

#include "core/error.h"
#include "sumo/readers.h"
#include "sumo/xml_util.h"

namespace parkrl {

std::vector<LaneSpec> read_net_lanes(const std::string& xml, const std::string& file) {
  const sumo_xml::Document doc(xml, file);
  const pugi::xml_node net = doc.doc().child("net");
  if (!net) throw_input_error(file, 1, "not a SUMO network: no <net> element");
  std::vector<LaneSpec> lanes;
  for (const pugi::xml_node& edge : net.children("edge")) {
    if (std::string(edge.attribute("function").value()) == "internal") continue;
    const std::string edge_id = doc.required(edge, "id");
    for (const pugi::xml_node& lane : edge.children("lane")) {
      LaneSpec spec;
      spec.id = doc.required(lane, "id");
      spec.edge_id = edge_id;
      // SUMO_const_laneWidth = 3.2 m is SUMO's default lane width.
      spec.width_m = doc.number(lane, "width", 3.2);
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
