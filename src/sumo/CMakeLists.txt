add_library(parkrl_sumo
  xml_util.cpp
  net_reader.cpp
  additional_reader.cpp
  roadside.cpp
  lot_loader.cpp
  writer.cpp
  occupancy_sim.cpp
  traffic_track.cpp
  traffic_sim.cpp
)
target_link_libraries(parkrl_sumo PUBLIC parkrl_core PRIVATE pugixml::pugixml SUMO::libsumocpp)
parkrl_internal_headers(parkrl_sumo)
