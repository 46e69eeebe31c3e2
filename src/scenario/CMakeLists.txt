add_library(parkrl_scenario
  spec_yaml.cpp
  occupancy.cpp
  generator.cpp
  scenario_json.cpp
  scenario_export.cpp
  vehicle_presets.cpp
  vehicle_yaml.cpp
  episode_json.cpp
)
target_link_libraries(parkrl_scenario PUBLIC parkrl_core parkrl_sumo
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
# Headers under internal/ are this library's own (they name heavy
# dependencies or implementation types): reachable only from its sources,
# which include them by bare name. tests/layout checks no one else does.
target_include_directories(parkrl_scenario PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)
