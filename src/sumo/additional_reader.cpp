#include <cmath>
#include <string>

#include "core/error.h"
#include "sumo/input_limits.h"
#include "sumo/readers.h"

#include "xml_util.h"

namespace parkrl {

namespace {

Params read_params(const sumo_xml::Document& doc, const pugi::xml_node& node) {
  Params params;
  for (const pugi::xml_node& p : node.children("param")) {
    params[doc.required(p, "key")] = doc.optional(p, "value", "");
  }
  return params;
}

ParkingAreaSpec read_area(const sumo_xml::Document& doc, const pugi::xml_node& node) {
  // The attribute set of parkingAreaType in SUMO 1.15's additional_file.xsd,
  // plus `lefthand`, which later SUMO versions accept.
  doc.check_attributes(node, {"id", "lane", "roadsideCapacity", "onRoad", "startPos", "endPos", "friendlyPos",
                              "lines", "width", "length", "angle", "name", "departPos", "lefthand"});
  ParkingAreaSpec area;
  area.id = doc.required(node, "id");
  area.lane_id = doc.required(node, "lane");
  area.start_pos_m = doc.number(node, "startPos", 0.0);
  area.end_pos_m = doc.number(node, "endPos", std::nan(""));  // NaN: the lane end, resolved in build_lot
  area.roadside_capacity = doc.integer(node, "roadsideCapacity", 0, sumo_limits::kMaxSlotsPerArea);
  if (area.roadside_capacity < 0) {
    doc.fail(node, "parkingArea '" + area.id + "': roadsideCapacity must be >= 0, found " +
                       std::to_string(area.roadside_capacity));
  }
  area.on_road = doc.boolean(node, "onRoad", false);
  area.friendly_pos = doc.boolean(node, "friendlyPos", false);
  area.lefthand = doc.boolean(node, "lefthand", false);
  area.width_m = doc.number(node, "width", 3.2);
  area.length_m = doc.number(node, "length", 0.0);
  area.angle_deg = doc.number(node, "angle", 0.0);
  if (area.width_m <= 0.0 || area.width_m > sumo_limits::kMaxSizeM) {
    doc.fail(node, "parkingArea '" + area.id + "': width must be in (0, 50] m (docs/input_limits.md)");
  }
  if (node.attribute("length") && (area.length_m <= 0.0 || area.length_m > sumo_limits::kMaxSizeM)) {
    doc.fail(node, "parkingArea '" + area.id + "': length must be in (0, 50] m (docs/input_limits.md)");
  }
  area.name = doc.optional(node, "name", "");
  area.lines = doc.optional(node, "lines", "");
  area.depart_pos = doc.optional(node, "departPos", "");
  area.params = read_params(doc, node);
  area.line = doc.line_of(node);
  return area;
}

RawSpace read_space(const sumo_xml::Document& doc, const pugi::xml_node& node, const ParkingAreaSpec& area) {
  doc.check_attributes(node, {"x", "y", "z", "name", "width", "length", "angle", "slope"});
  RawSpace space;
  space.position_m = {doc.required_number(node, "x"), doc.required_number(node, "y")};
  // A space inherits width, length and angle from its parkingArea (SUMO's
  // NLHandler::addParkingSpace); an area length of 0 means 7.5 m there.
  space.width_m = doc.number(node, "width", area.width_m);
  space.length_m = doc.number(node, "length", area.length_m > 0.0 ? area.length_m : 7.5);
  space.angle_deg = doc.number(node, "angle", area.angle_deg);
  if (space.width_m <= 0.0 || space.length_m <= 0.0 || space.width_m > sumo_limits::kMaxSizeM ||
      space.length_m > sumo_limits::kMaxSizeM) {
    doc.fail(node, "space width and length must be in (0, 50] m (docs/input_limits.md)");
  }
  space.name = doc.optional(node, "name", "");
  space.line = doc.line_of(node);
  return space;
}

// Roadside slots plus the <space> elements read so far.
int area_slots(const ParkingAreaSpec& area, const std::vector<RawSpace>& spaces) {
  return area.roadside_capacity + static_cast<int>(spaces.size());
}

}  // namespace

AdditionalContent read_additional(const std::string& xml, const std::string& file) {
  const sumo_xml::Document doc(xml, file);
  const pugi::xml_node root = doc.doc().child("additional");
  if (!root) throw_input_error(file, 1, "not a SUMO additional file: no <additional> element");
  AdditionalContent content;
  for (const pugi::xml_node& node : root.children()) {
    const std::string tag = node.name();
    if (tag == "parkingArea") {
      content.areas.push_back(read_area(doc, node));
      std::vector<RawSpace> spaces;
      for (const pugi::xml_node& s : node.children("space")) {
        if (area_slots(content.areas.back(), spaces) >= sumo_limits::kMaxSlotsPerArea) {
          doc.fail(s, "parkingArea '" + content.areas.back().id + "' has more than " +
                          std::to_string(sumo_limits::kMaxSlotsPerArea) + " slots (docs/input_limits.md)");
        }
        spaces.push_back(read_space(doc, s, content.areas.back()));
      }
      content.spaces.push_back(std::move(spaces));
    } else if (tag == "poly") {
      RawPoly poly{doc.required(node, "id"), doc.optional(node, "type", ""), doc.shape(node, "shape"), doc.line_of(node)};
      content.polys.push_back(std::move(poly));
    } else if (tag == "poi") {
      MarkerSpec marker;
      marker.id = doc.required(node, "id");
      marker.type = doc.optional(node, "type", "");
      marker.position_m = {doc.required_number(node, "x"), doc.required_number(node, "y")};
      marker.heading_rad = navi_deg_to_heading_rad(doc.number(node, "angle", 0.0));
      marker.params = read_params(doc, node);
      if (marker.type == "parkrl.milestone") {
        // The generator reads the milestone's radius from here (scenario/generator.cpp).
        for (const pugi::xml_node& p : node.children("param")) {
          if (std::string(p.attribute("key").value()) != "radius_m") continue;
          const double radius_m = doc.number(p, "value", 0.0);
          if (!(radius_m > 0.0 && radius_m <= sumo_limits::kMaxSizeM)) {
            doc.fail(p, "param 'radius_m' must be in (0, " + std::to_string(static_cast<int>(sumo_limits::kMaxSizeM)) +
                            "] m, found '" + p.attribute("value").value() + "'");
          }
        }
      }
      content.markers.push_back(std::move(marker));
    }
    // Other SUMO additionals (detectors, vTypes, ...) are legal and not ours.
  }
  return content;
}

}  // namespace parkrl
