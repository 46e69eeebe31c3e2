#include "sumo/writer.h"

#include <pugixml.hpp>

#include <cstdio>
#include <sstream>

#include "sumo/placement.h"

namespace parkrl {

std::string sumo_number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", value);
  std::string text(buffer);
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

namespace {

std::string to_text(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "    ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

void set(pugi::xml_node node, const char* name, double value) { node.append_attribute(name) = sumo_number(value).c_str(); }
void set(pugi::xml_node node, const char* name, const std::string& value) { node.append_attribute(name) = value.c_str(); }

pugi::xml_node schema_root(pugi::xml_document& doc, const char* tag, const char* xsd) {
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child(tag);
  root.append_attribute("xmlns:xsi") = "http://www.w3.org/2001/XMLSchema-instance";
  root.append_attribute("xsi:noNamespaceSchemaLocation") = (std::string("http://sumo.dlr.de/xsd/") + xsd).c_str();
  return root;
}

const char* poly_type(StaticKind kind) {
  switch (kind) {
    case StaticKind::kWall: return "parkrl.wall";
    case StaticKind::kCurb: return "parkrl.curb";
    case StaticKind::kPillar: return "parkrl.pillar";
    case StaticKind::kParkedCar: return "parkrl.car";
  }
  return "parkrl.wall";
}

}  // namespace

std::string additional_xml(const SumoExport& lot) {
  pugi::xml_document doc;
  pugi::xml_node root = schema_root(doc, "additional", "additional_file.xsd");
  for (const ExportSpace& s : lot.spaces) {
    pugi::xml_node area = root.append_child("parkingArea");
    set(area, "id", s.area_id);
    set(area, "lane", s.lane_id);
    set(area, "startPos", 0.0);
    set(area, "endPos", s.lane_length_m);
    set(area, "roadsideCapacity", std::string("0"));
    pugi::xml_node space = area.append_child("space");
    const SumoSpace sumo = footprint_to_space(s.footprint);
    set(space, "x", sumo.xy_m.x());
    set(space, "y", sumo.xy_m.y());
    set(space, "width", s.footprint.width_m);
    set(space, "length", s.footprint.length_m);
    set(space, "angle", sumo.angle_deg);
    if (!s.name.empty()) set(space, "name", s.name);
  }
  for (const StaticBox& b : lot.statics) {
    pugi::xml_node poly = root.append_child("poly");
    set(poly, "id", b.id);
    set(poly, "type", std::string(poly_type(b.kind)));
    set(poly, "color", std::string(b.kind == StaticKind::kParkedCar ? "blue" : "gray"));
    set(poly, "fill", std::string("1"));
    std::string shape;
    for (const Vec2& c : b.box.corners()) shape += sumo_number(c.x()) + "," + sumo_number(c.y()) + " ";
    shape.pop_back();
    set(poly, "shape", shape);
  }
  for (const MarkerSpec& m : lot.markers) {
    pugi::xml_node poi = root.append_child("poi");
    set(poi, "id", m.id);
    set(poi, "type", m.type);
    set(poi, "x", m.position_m.x());
    set(poi, "y", m.position_m.y());
    set(poi, "angle", heading_rad_to_navi_deg(m.heading_rad));
    for (const auto& [key, value] : m.params) {
      pugi::xml_node p = poi.append_child("param");
      set(p, "key", key);
      set(p, "value", value);
    }
  }
  return to_text(doc);
}

std::string routes_xml(const SumoExport& lot) {
  pugi::xml_document doc;
  pugi::xml_node root = schema_root(doc, "routes", "routes_file.xsd");
  for (const ExportVehicle& v : lot.vehicles) {
    pugi::xml_node type = root.append_child("vType");
    set(type, "id", "type_" + v.id);
    set(type, "length", v.length_m);
    set(type, "width", v.width_m);
    set(type, "minGap", 0.5);
  }
  // Vehicles enter one after another and park in their own space; once all
  // have arrived the lot stands as the scenario describes.
  constexpr double kDepartInterval_s = 2.0;
  for (size_t i = 0; i < lot.vehicles.size(); ++i) {
    const ExportVehicle& v = lot.vehicles[i];
    pugi::xml_node veh = root.append_child("vehicle");
    set(veh, "id", v.id);
    set(veh, "type", "type_" + v.id);
    set(veh, "depart", kDepartInterval_s * static_cast<double>(i));
    pugi::xml_node route = veh.append_child("route");
    set(route, "edges", v.edge_id);
    pugi::xml_node stop = veh.append_child("stop");
    set(stop, "parkingArea", v.area_id);
    set(stop, "duration", 1e6);
    set(stop, "parking", std::string("true"));
  }
  // Moving traffic after them, with the drivers of parkrl's own run.
  for (const ExportTraffic& t : lot.traffic) {
    pugi::xml_node type = root.append_child("vType");
    set(type, "id", "type_" + t.id);
    if (t.pedestrian) {
      set(type, "vClass", std::string("pedestrian"));
      set(type, "length", t.length_m);
      set(type, "width", t.width_m);
      set(type, "maxSpeed", t.max_speed_m_s);
      set(type, "speedDev", 0.0);
      pugi::xml_node person = root.append_child("person");
      set(person, "id", t.id);
      set(person, "type", "type_" + t.id);
      set(person, "depart", t.depart_s);
      set(person, "departPos", t.depart_pos_m);
      pugi::xml_node walk = person.append_child("walk");
      set(walk, "edges", t.edge_id);
      set(walk, "arrivalPos", t.walk_to_pos_m);
      continue;
    }
    set(type, "length", t.length_m);
    set(type, "width", t.width_m);
    set(type, "maxSpeed", t.max_speed_m_s);
    set(type, "sigma", 0.0);
    set(type, "speedDev", 0.0);
    pugi::xml_node veh = root.append_child("vehicle");
    set(veh, "id", t.id);
    set(veh, "type", "type_" + t.id);
    set(veh, "depart", t.depart_s);
    set(veh, "departLane", std::string("first"));
    set(veh, "departPos", t.depart_pos_m);
    set(veh, "departSpeed", std::string(t.depart_standing ? "0" : "max"));
    if (t.stop_pos_m >= 0.0) set(veh, "arrivalPos", t.stop_pos_m);
    set(veh.append_child("route"), "edges", t.edge_id);
    if (t.stop_pos_m >= 0.0) {
      pugi::xml_node stop = veh.append_child("stop");
      set(stop, "lane", t.edge_id + "_0");
      set(stop, "endPos", t.stop_pos_m);
      set(stop, "duration", t.stop_s);
    }
  }
  return to_text(doc);
}

std::string sumocfg_xml(const std::string& net_file, const std::string& additional_file, const std::string& routes_file,
                        const SumoTimes& times) {
  pugi::xml_document doc;
  pugi::xml_node root = schema_root(doc, "configuration", "sumoConfiguration.xsd");
  pugi::xml_node input = root.append_child("input");
  set(input.append_child("net-file"), "value", net_file);
  set(input.append_child("additional-files"), "value", additional_file);
  set(input.append_child("route-files"), "value", routes_file);
  pugi::xml_node time = root.append_child("time");
  set(time.append_child("end"), "value", times.end_s);
  if (times.step_length_s > 0.0) set(time.append_child("step-length"), "value", times.step_length_s);
  if (times.drop_late_departures || times.steady_pedestrians) {
    pugi::xml_node processing = root.append_child("processing");
    if (times.drop_late_departures) set(processing.append_child("max-depart-delay"), "value", 0.0);
    if (times.steady_pedestrians) set(processing.append_child("pedestrian.striping.dawdling"), "value", 0.0);
  }
  return to_text(doc);
}

}  // namespace parkrl
