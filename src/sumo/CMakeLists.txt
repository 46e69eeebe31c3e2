add_library(parkrl_sumo
  xml_util.cpp
  net_reader.cpp
  additional_reader.cpp
  roadside.cpp
  lot_loader.cpp
  writer.cpp
  occupancy_sim.cpp
)
target_link_libraries(parkrl_sumo PUBLIC parkrl_core PRIVATE pugixml::pugixml SUMO::libsumocpp)
# Headers under internal/ are this library's own (they name heavy
# dependencies or implementation types): reachable only from its sources,
# which include them by bare name. tests/layout checks no one else does.
target_include_directories(parkrl_sumo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
